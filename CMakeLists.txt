cmake_minimum_required(VERSION 3.25)
project(poplar VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()

option(POPLAR_WERROR "Treat warnings as errors" OFF)
option(POPLAR_BUILD_TESTS "Build the test suite" ON)
option(POPLAR_BUILD_BENCH "Build the benchmarks" ON)
option(POPLAR_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POPLAR_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies the sanitizers)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
    add_compile_options(-Wno-restrict)
endif()
if(POPLAR_WERROR)
    add_compile_options(-Werror)
endif()

include(cmake/poplar_module.cmake)
include(cmake/poplar_sanitizers.cmake)

# Third-party dependencies (Debian 12 packages; scripts/setup.sh installs them).
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
add_library(glpk::glpk UNKNOWN IMPORTED)
set_target_properties(glpk::glpk PROPERTIES IMPORTED_LOCATION ${GLPK_LIBRARY} INTERFACE_INCLUDE_DIRECTORIES ${GLPK_INCLUDE_DIR})
# Optional: MPI distributes the rollouts of simulate and validate over ranks (docs/distributed.md).
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only
find_package(MPI COMPONENTS CXX)
option(POPLAR_WITH_MPI "Distribute the rollouts of simulate and validate over MPI ranks" ${MPI_CXX_FOUND})
if(POPLAR_WITH_MPI AND NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "POPLAR_WITH_MPI is on but no MPI was found (Debian: libopenmpi-dev openmpi-bin)")
endif()

add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(tools)

if(POPLAR_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(POPLAR_FUZZ)
    add_subdirectory(tests/fuzz)
endif()
