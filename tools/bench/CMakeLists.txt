find_package(benchmark REQUIRED)

add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE poplar::garden benchmark::benchmark)
target_compile_definitions(bench_world PRIVATE POPLAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Planner benchmarks (docs/benchmarks.md, "Planner") and the paper-reproduction tables (docs/paper-reproduction.md).
add_executable(bench_planner bench_planner.cpp layered_model.cpp)
target_link_libraries(bench_planner PRIVATE poplar::solve poplar::io poplar::garden benchmark::benchmark)
target_compile_definitions(bench_planner PRIVATE POPLAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(paper_tables paper_tables.cpp)
target_link_libraries(paper_tables PRIVATE poplar::solve poplar::io nlohmann_json::nlohmann_json)

# Rollout throughput, physics and model engines (docs/benchmarks.md, "Rollouts").
add_executable(bench_rollouts bench_rollouts.cpp)
target_link_libraries(bench_rollouts PRIVATE poplar::garden poplar::io benchmark::benchmark)
target_compile_definitions(bench_rollouts PRIVATE POPLAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# PrefLTLf -> PDFA compile times (docs/benchmarks.md, "Preferences").
add_executable(bench_prefs bench_prefs.cpp)
target_link_libraries(bench_prefs PRIVATE poplar::prefs poplar::io benchmark::benchmark)
target_compile_definitions(bench_prefs PRIVATE POPLAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Cyclic (charger) gardens against acyclic ones, and the cost of interval iteration against 1 / bee.failure
# (docs/benchmarks.md, "Cyclic gardens").
add_executable(bench_cyclic bench_cyclic.cpp)
target_link_libraries(bench_cyclic PRIVATE poplar::solve poplar::io poplar::garden benchmark::benchmark)
target_compile_definitions(bench_cyclic PRIVATE POPLAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The implicit product on gardens of growing size: generated MDP rows, exploration, solver set-up, one solve
# (docs/benchmarks.md, "Scale").
add_executable(bench_implicit bench_implicit.cpp)
target_link_libraries(bench_implicit PRIVATE poplar::solve poplar::io poplar::garden benchmark::benchmark)
target_compile_definitions(bench_implicit PRIVATE POPLAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The exact front on the implicit product of the garden generated on demand, 1 and 2 threads (docs/benchmarks.md,
# "Scale (issue 17)").
add_executable(bench_front bench_front.cpp)
target_link_libraries(bench_front PRIVATE poplar::solve poplar::io poplar::garden benchmark::benchmark)
target_compile_definitions(bench_front PRIVATE POPLAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
