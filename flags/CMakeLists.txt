# clawplan_flags: the command-line flags of grasp_client, grasp_server and
# claw_adapter (flag_parser.h), with unit-suffixed and range-checked values
# (flag_values.h), environment-variable fallbacks (environment.h), token
# files (token_file.h), the client tools' connection flags
# (client_connection.h), and the exit codes every tool shares (exit_codes.h).
add_library(clawplan_flags STATIC client_connection.cc environment.cc exit_codes.cc
                           flag_parser.cc flag_values.cc token_file.cc)
target_include_directories(clawplan_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_flags PUBLIC clawplan_base Eigen3::Eigen)
