find_package(CLI11 REQUIRED)

file(GLOB POPLAR_CLI_SOURCES CONFIGURE_DEPENDS poplar/*.cpp)
add_executable(poplar ${POPLAR_CLI_SOURCES})
target_link_libraries(poplar PRIVATE poplar::base poplar::io poplar::solve poplar::rollout poplar::garden
                                     poplar::validation poplar::regression CLI11::CLI11 ${CMAKE_DL_LIBS})
# Its drawing code is the drawing module, loaded on demand from the executable's folder (tools/poplar/drawing.h).
set(POPLAR_CLI_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
add_subdirectory(drawing)
add_dependencies(poplar poplar_drawing)
target_compile_definitions(poplar PRIVATE POPLAR_DRAWING_MODULE="$<TARGET_FILE_NAME:poplar_drawing>")
if(POPLAR_WITH_MPI)
    target_link_libraries(poplar PRIVATE MPI::MPI_CXX)
    target_compile_definitions(poplar PRIVATE POPLAR_WITH_MPI)
endif()

if(POPLAR_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
endif()
