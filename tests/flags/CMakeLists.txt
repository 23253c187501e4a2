# flags/: the parser's grammar and its environment-variable fallbacks
# (flag_parser_test.cc), every value helper (flag_values_test.cc) and token
# files (token_file_test.cc).
clawplan_add_test(flags_test flag_parser_test.cc flag_values_test.cc token_file_test.cc)
target_link_libraries(flags_test PRIVATE clawplan_flags clawplan_test_support)
