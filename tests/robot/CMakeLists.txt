# The robot side (robot/): driver, controller, simulated claw, adapter.

# driver/: the Modbus driver against PlantModbusServer on loopback, and its
# reply handling as plain functions (also fuzzed, tests/fuzz).
clawplan_add_test(claw_modbus_driver_test driver/modbus_claw_driver_test.cc)
target_link_libraries(claw_modbus_driver_test PRIVATE clawplan_claw_driver clawplan_claw_sim)
clawplan_add_test(claw_modbus_reply_test driver/modbus_reply_test.cc)
target_link_libraries(claw_modbus_reply_test PRIVATE clawplan_claw_driver)

# controller/: ClawController against FakeClawDriver (a fake ClawDriver: a
# plant with fault injection).
clawplan_add_test(claw_controller_test controller/claw_controller_test.cc
                  controller/fake_claw_driver.cc)
target_link_libraries(claw_controller_test PRIVATE clawplan_claw_control)

# sim/: SimulatedPlant dynamics and faults, and PlantModbusServer against a
# plain libmodbus client (function codes the driver does not use).
clawplan_add_test(claw_plant_test sim/simulated_plant_test.cc)
target_link_libraries(claw_plant_test PRIVATE clawplan_claw_sim)
clawplan_add_test(claw_plant_modbus_server_test sim/plant_modbus_server_test.cc)
target_link_libraries(claw_plant_modbus_server_test PRIVATE clawplan_claw_sim
                      PkgConfig::LIBMODBUS)

# adapter/: claw_adapter end to end (a real grasp_server, a PlantModbusServer
# over a real-time SimulatedPlant, the adapter as a subprocess on pipes) and
# its pieces in process.
clawplan_add_test(claw_adapter_test adapter/claw_adapter_test.cc adapter/pipe_process.cc)
target_link_libraries(claw_adapter_test PRIVATE clawplan_claw_sim clawplan_test_support
                      clawplan_claw_json nlohmann_json::nlohmann_json)
target_compile_definitions(claw_adapter_test PRIVATE
  GRASP_SERVER="$<TARGET_FILE:grasp_server>"
  CLAW_ADAPTER="$<TARGET_FILE:claw_adapter>")
add_dependencies(claw_adapter_test grasp_server claw_adapter)

clawplan_add_test(claw_adapter_units_test adapter/adapter_units_test.cc)
target_link_libraries(claw_adapter_units_test PRIVATE clawplan_adapter clawplan_claw_sim
                      clawplan_test_support)

# adapter/: claw_adapter's flags, in process (ParseAdapterFlags) and on the
# binary (bad values exit 2 naming the flag, missing files 3).
clawplan_add_test(claw_adapter_flags_test adapter/adapter_flags_test.cc)
target_link_libraries(claw_adapter_flags_test PRIVATE clawplan_adapter clawplan_test_support)
target_compile_definitions(claw_adapter_flags_test PRIVATE
  CLAW_ADAPTER="$<TARGET_FILE:claw_adapter>")
add_dependencies(claw_adapter_flags_test claw_adapter)

# adapter/: ClawAdapter::Run in process over a SimulatedClawDriver (no
# Modbus) against a real grasp_server.
clawplan_add_test(claw_adapter_run_test adapter/claw_adapter_run_test.cc)
target_link_libraries(claw_adapter_run_test PRIVATE clawplan_adapter clawplan_claw_sim
                      clawplan_test_support nlohmann_json::nlohmann_json)
target_compile_definitions(claw_adapter_run_test PRIVATE GRASP_SERVER="$<TARGET_FILE:grasp_server>")
add_dependencies(claw_adapter_run_test grasp_server)
