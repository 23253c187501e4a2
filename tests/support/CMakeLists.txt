# Test support: a real grasp_server process on loopback.
add_library(clawplan_test_server STATIC server_process.cc)
target_include_directories(clawplan_test_server PUBLIC ${PROJECT_SOURCE_DIR}/tests)
