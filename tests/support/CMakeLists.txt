# Test support shared by the test folders (include as "support/NAME.h").
#
# clawplan_test_support: plain C++ and POSIX only. A real grasp_server
# process on loopback, temporary directories and whole-file reads and
# writes, running a command line with its output captured, and throwaway
# TLS certificates made with the openssl command.
add_library(clawplan_test_support STATIC
  command_run.cc
  server_process.cc
  temp_dir.cc
  test_certificates.cc
)
target_include_directories(clawplan_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)

# clawplan_test_wall_requests: rough walls and the AnalyzeRequests built
# from them. Apart from the rest because clawplan_api brings in gRPC.
add_library(clawplan_test_wall_requests STATIC wall_requests.cc)
target_include_directories(clawplan_test_wall_requests PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(clawplan_test_wall_requests PUBLIC clawplan_core clawplan_api)
