# The robot side: what runs next to the claw.
#   driver/      clawplan_claw_driver: valves and sensors (ClawDriver) over
#                Modbus TCP/RTU (libmodbus); register map in REGISTER_MAP.md
#   controller/  clawplan_claw_control: the pressure state machine
#   adapter/     claw_adapter: scans in, plans from grasp_server, claw driven
#   sim/         clawplan_claw_sim: a simulated pneumatic claw (a test fake,
#                never linked by the adapter) and sim_claw, the same plant
#                as a Modbus TCP server on loopback for trying the adapter
#                without hardware
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBMODBUS REQUIRED IMPORTED_TARGET GLOBAL libmodbus)
add_subdirectory(driver)
add_subdirectory(controller)
add_subdirectory(sim)
add_subdirectory(adapter)
