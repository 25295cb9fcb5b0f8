file(GLOB POPLAR_PLANNER_SOURCES CONFIGURE_DEPENDS src/*.cpp)
poplar_module(planner
    SOURCES ${POPLAR_PLANNER_SOURCES}
    PUBLIC_DEPS yaml-cpp nlohmann_json::nlohmann_json
    PRIVATE_DEPS Eigen3::Eigen glpk::glpk)
target_compile_options(poplar_planner PRIVATE -ffp-contract=off)  # lane_sweep.cpp: identical results on every ISA
