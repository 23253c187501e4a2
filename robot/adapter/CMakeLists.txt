# claw_adapter: the robot-side daemon (PROTOCOL.md). clawplan_adapter holds
# everything but main().
add_library(clawplan_adapter STATIC
  driver_cylinder_io.cc
  motion_protocol.cc
  plan_streamer.cc
  scan_source.cc
)
target_include_directories(clawplan_adapter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_adapter PUBLIC clawplan_core clawplan_api clawplan_client
                      clawplan_claw_driver clawplan_claw_control
                      nlohmann_json::nlohmann_json Threads::Threads)

add_executable(claw_adapter claw_adapter_main.cc)
target_link_libraries(claw_adapter PRIVATE clawplan_adapter clawplan_claw_json)
