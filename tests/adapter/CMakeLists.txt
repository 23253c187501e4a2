# claw_adapter end to end: a real grasp_server, a PlantModbusServer over a
# real-time SimulatedPlant, and the adapter as a subprocess on pipes.
clawplan_add_test(claw_adapter_test claw_adapter_test.cc pipe_process.cc)
target_link_libraries(claw_adapter_test PRIVATE clawplan_claw_driver clawplan_test_support clawplan_claw_json
                      nlohmann_json::nlohmann_json)
target_compile_definitions(claw_adapter_test PRIVATE
  GRASP_SERVER="$<TARGET_FILE:grasp_server>"
  CLAW_ADAPTER="$<TARGET_FILE:claw_adapter>")
add_dependencies(claw_adapter_test grasp_server claw_adapter)

clawplan_add_test(claw_adapter_units_test adapter_units_test.cc)
target_link_libraries(claw_adapter_units_test PRIVATE clawplan_adapter clawplan_test_support)
