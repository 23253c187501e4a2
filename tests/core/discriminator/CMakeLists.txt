# The 3D discriminator against the brute-force oracle (oracle_cases: the
# randomized and degenerate clouds every fast path is checked on).
add_library(clawplan_oracle_cases STATIC oracle_cases.cc)
target_include_directories(clawplan_oracle_cases PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(clawplan_oracle_cases PUBLIC Eigen3::Eigen)

clawplan_add_test(discriminator_oracle_test discriminator_oracle_test.cc)
target_link_libraries(discriminator_oracle_test PRIVATE clawplan_oracle_cases)
clawplan_add_test(discriminator_cases_test discriminator_cases_test.cc)
clawplan_add_test(paper_trends_test paper_trends_test.cc)
clawplan_add_test(occupancy_grid_test occupancy_grid_test.cc)
