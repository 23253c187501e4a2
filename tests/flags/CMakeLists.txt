# flags/: the parser's grammar and its environment-variable fallbacks
# (flag_parser_test.cc), and every value helper (flag_values_test.cc).
clawplan_add_test(flags_test flag_parser_test.cc flag_values_test.cc)
target_link_libraries(flags_test PRIVATE clawplan_flags)
