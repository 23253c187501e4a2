# A simulated pneumatic claw: for tests and for trying the adapter without
# hardware. Never linked by claw_adapter.
add_library(clawplan_claw_sim STATIC
  simulated_plant.cc
  simulated_claw_driver.cc
  plant_modbus_server.cc
)
target_include_directories(clawplan_claw_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_claw_sim PUBLIC clawplan_claw_driver Threads::Threads
                      PRIVATE PkgConfig::LIBMODBUS)

add_executable(sim_claw sim_claw_main.cc)
target_link_libraries(sim_claw PRIVATE clawplan_claw_sim clawplan_flags)
