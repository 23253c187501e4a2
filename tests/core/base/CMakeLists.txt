clawplan_add_test(units_test units_test.cc)
