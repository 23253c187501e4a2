# Benchmarks (Google Benchmark). Built with the project, never run by ctest.
find_package(benchmark REQUIRED)
add_executable(discriminator_bench discriminator_bench.cc)
target_link_libraries(discriminator_bench PRIVATE clawplan_core clawplan_oracle benchmark::benchmark)
add_executable(pose_planner_bench pose_planner_bench.cc)
target_link_libraries(pose_planner_bench PRIVATE clawplan_core benchmark::benchmark)
add_executable(multiscale_bench multiscale_bench.cc)
target_link_libraries(multiscale_bench PRIVATE clawplan_core benchmark::benchmark)
