# The catch model's calibration against exact ground truth (issue 12).
add_library(clawplan_catch_calibration STATIC catch_calibration.cc)
target_link_libraries(clawplan_catch_calibration PUBLIC clawplan_core)
add_executable(catch_calibration catch_calibration_main.cc)
target_link_libraries(catch_calibration PRIVATE clawplan_catch_calibration)
# 15 walls, the issue's criteria (about a minute in a plain build).
add_test(NAME catch_calibration COMMAND catch_calibration --walls 15 --check)
set_tests_properties(catch_calibration PROPERTIES TIMEOUT 1800 LABELS calibration)
