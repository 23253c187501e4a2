add_library(clawplan_claw_driver STATIC
  cylinder.cc
  register_map.cc
  modbus_claw_driver.cc
  modbus_reply.cc
)
target_include_directories(clawplan_claw_driver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_claw_driver PUBLIC clawplan_base Threads::Threads
                      PRIVATE PkgConfig::LIBMODBUS)
