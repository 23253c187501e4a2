# clawplan_claw_control: the pressure state machine over claw::ClawDriver
# (the interface only: the controller never sees Modbus).
add_library(clawplan_claw_control STATIC
  claw_controller.cc
  claw_controller_options.cc
  claw_state.cc
  control_event_log.cc
)
target_include_directories(clawplan_claw_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_claw_control PUBLIC clawplan_claw_interface clawplan_base)
