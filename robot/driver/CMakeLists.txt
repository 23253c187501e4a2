# clawplan_claw_interface: the claw's hardware interface only (ClawDriver,
# claw_driver.h; the cylinders and valve commands, cylinder.h). What the
# controller links: no Modbus.
add_library(clawplan_claw_interface STATIC cylinder.cc)
target_include_directories(clawplan_claw_interface PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_claw_interface PUBLIC clawplan_base)

# clawplan_claw_driver: the Modbus TCP/RTU backend of ClawDriver (libmodbus)
# and its register map (REGISTER_MAP.md).
add_library(clawplan_claw_driver STATIC
  register_map.cc
  modbus_claw_driver.cc
  modbus_reply.cc
)
target_include_directories(clawplan_claw_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_claw_driver PUBLIC clawplan_claw_interface clawplan_base
                      Threads::Threads PRIVATE PkgConfig::LIBMODBUS)
