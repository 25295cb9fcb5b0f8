# poplar_module(NAME [SOURCES...] [PUBLIC_DEPS targets...] [PRIVATE_DEPS targets...]): the library poplar::NAME of
# the calling folder: its sources (by default every src/*.cpp), its public headers in include/poplar/NAME/. List as
# PUBLIC_DEPS exactly the targets that the public headers need, everything else as PRIVATE_DEPS. The layering test
# (tests/layering) checks both lists against the #include lines of the folder.
function(poplar_module name)
    cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
    if(NOT ARG_SOURCES)
        file(GLOB ARG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
    endif()
    if(NOT ARG_SOURCES)
        message(STATUS "poplar: module ${name} has no sources yet; skipped")
        return()
    endif()
    add_library(poplar_${name} ${ARG_SOURCES})
    add_library(poplar::${name} ALIAS poplar_${name})
    target_include_directories(poplar_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
    target_link_libraries(poplar_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    # Position-independent, as the drawing module (a shared library, tools/drawing) links the libraries in; the
    # code stays as fast as the executables' (no calls through the PLT within a library).
    set_target_properties(poplar_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(poplar_${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
    set_property(GLOBAL APPEND PROPERTY POPLAR_MODULES ${name})
    set_property(GLOBAL PROPERTY POPLAR_MODULE_${name}_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    set_property(GLOBAL PROPERTY POPLAR_MODULE_${name}_PUBLIC ${ARG_PUBLIC_DEPS})
    set_property(GLOBAL PROPERTY POPLAR_MODULE_${name}_PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# poplar_test(NAME [SOURCES...] DEPS targets...): the Catch2 executable test_NAME of tests/NAME/ (by default every
# *.cpp of the calling folder), registered with ctest, its tests prefixed "NAME: ".
function(poplar_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
    if(NOT ARG_SOURCES)
        file(GLOB ARG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
    endif()
    if(NOT ARG_SOURCES)
        return()
    endif()
    add_executable(test_${name} ${ARG_SOURCES})
    target_link_libraries(test_${name} PRIVATE ${ARG_DEPS} Catch2::Catch2WithMain)
    target_compile_definitions(test_${name} PRIVATE POPLAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    catch_discover_tests(test_${name} TEST_PREFIX "${name}: " PROPERTIES LABELS ${name})
endfunction()
