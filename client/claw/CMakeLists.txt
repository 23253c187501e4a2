# clawplan_claw_driver: the claw's valve/sensor driver (ClawDriver) with its
# Modbus backend (libmodbus, TCP or RTU) and the test fakes
# (SimulatedPlant, SimulatedClawDriver, PlantModbusServer).
# Headers are included as "claw/...". Register map: REGISTER_MAP.md.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMODBUS REQUIRED IMPORTED_TARGET GLOBAL libmodbus)

add_library(clawplan_claw_driver STATIC
  cylinder.cc
  register_map.cc
  simulated_plant.cc
  simulated_claw_driver.cc
  modbus_claw_driver.cc
  modbus_reply.cc
  plant_modbus_server.cc
)
target_include_directories(clawplan_claw_driver PUBLIC ${PROJECT_SOURCE_DIR}/client)
target_link_libraries(clawplan_claw_driver PUBLIC clawplan_core Threads::Threads
                      PRIVATE PkgConfig::LIBMODBUS)
