# poplar::solve: policies, the weighted solver, the Pareto front and the planning job.
poplar_module(solve
    PUBLIC_DEPS poplar::model poplar::automata poplar::product poplar::base nlohmann_json::nlohmann_json
    PRIVATE_DEPS Eigen3::Eigen glpk::glpk)
target_compile_options(poplar_solve PRIVATE -ffp-contract=off)  # lane_sweep.cpp: identical results on every ISA
