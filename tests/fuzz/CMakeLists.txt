# libFuzzer targets (see README.md here and deploy/fuzz.sh). Only with
# -DCLAWPLAN_BUILD_FUZZERS=ON and clang: the top-level CMakeLists.txt then
# compiles all project code with -fsanitize=address,undefined and
# libFuzzer's coverage instrumentation; the targets below link the libFuzzer
# driver with -fsanitize=fuzzer.
#
# Each target also becomes a ctest test "fuzz_regression_<target>": it runs
# the target once over every file of corpus/<target>/ and
# regressions/<target>/ (-runs=0, no mutation), so every seed and every
# input that once crashed is re-checked by plain `ctest` in the fuzz build.
set(CLAWPLAN_FUZZ_TARGETS "" CACHE INTERNAL "")

function(clawplan_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # regressions/<target>/ is looked for when the test runs, so a new one
  # needs no re-configure.
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  add_test(NAME fuzz_regression_${name}
           COMMAND sh -c "if [ -d \"$1\" ]; then exec \"$0\" -runs=0 -timeout=30 -rss_limit_mb=2048 \"$2\" \"$1\"; else exec \"$0\" -runs=0 -timeout=30 -rss_limit_mb=2048 \"$2\"; fi"
                   $<TARGET_FILE:${name}> ${regressions} ${corpus})
  set_tests_properties(fuzz_regression_${name} PROPERTIES TIMEOUT 600 LABELS fuzz)
  set(CLAWPLAN_FUZZ_TARGETS ${CLAWPLAN_FUZZ_TARGETS} ${name} CACHE INTERNAL "")
endfunction()

clawplan_add_fuzzer(pcd_reader_fuzzer clawplan_core)
clawplan_add_fuzzer(ply_reader_fuzzer clawplan_core)
clawplan_add_fuzzer(xyz_reader_fuzzer clawplan_core)

add_library(clawplan_fuzz_request STATIC request_fuzz.cc)
target_link_libraries(clawplan_fuzz_request PUBLIC clawplan_api clawplan_core)
clawplan_add_fuzzer(analyze_request_fuzzer clawplan_fuzz_request)
clawplan_add_fuzzer(plan_grasp_request_fuzzer clawplan_fuzz_request)

clawplan_add_fuzzer(modbus_reply_fuzzer clawplan_claw_driver)

# One target that builds every fuzzer (deploy/fuzz.sh builds it).
add_custom_target(fuzzers DEPENDS ${CLAWPLAN_FUZZ_TARGETS})
