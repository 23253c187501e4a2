# The claw driver: SimulatedPlant dynamics and faults, SimulatedClawDriver,
# and ModbusClawDriver against PlantModbusServer on loopback.
clawplan_add_test(claw_plant_test simulated_plant_test.cc)
target_link_libraries(claw_plant_test PRIVATE clawplan_claw_driver)

clawplan_add_test(claw_modbus_driver_test modbus_claw_driver_test.cc)
target_link_libraries(claw_modbus_driver_test PRIVATE clawplan_claw_driver)

# PlantModbusServer against a plain libmodbus client (function codes the
# driver does not use).
clawplan_add_test(claw_plant_modbus_server_test plant_modbus_server_test.cc)
target_link_libraries(claw_plant_modbus_server_test PRIVATE clawplan_claw_driver
                      PkgConfig::LIBMODBUS)

# The driver's reply handling as plain functions (also fuzzed, tests/fuzz).
clawplan_add_test(claw_modbus_reply_test modbus_reply_test.cc)
target_link_libraries(claw_modbus_reply_test PRIVATE clawplan_claw_driver)
