# ClawController against FakeCylinderIo (a plant with fault injection).
clawplan_add_test(claw_controller_test claw_controller_test.cc fake_cylinder_io.cc)
target_link_libraries(claw_controller_test PRIVATE clawplan_claw_control)
target_include_directories(claw_controller_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
