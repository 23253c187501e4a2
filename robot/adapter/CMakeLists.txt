# claw_adapter: the robot-side daemon (PROTOCOL.md). clawplan_adapter holds
# everything but main(): ClawAdapter and its pieces.
add_library(clawplan_adapter STATIC
  adapter_flags.cc
  claw_adapter.cc
  link_watching_driver.cc
  motion_protocol.cc
  plan_streamer.cc
  scan_source.cc
)
target_include_directories(clawplan_adapter PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_adapter PUBLIC clawplan_core clawplan_api clawplan_client
                      clawplan_claw_interface clawplan_claw_control clawplan_claw_json
                      clawplan_flags nlohmann_json::nlohmann_json Threads::Threads)

# The Modbus backend is main's choice of driver, not the library's.
add_executable(claw_adapter claw_adapter_main.cc)
target_link_libraries(claw_adapter PRIVATE clawplan_adapter clawplan_claw_driver)
