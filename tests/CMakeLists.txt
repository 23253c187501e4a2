# The whole test suite; ./deploy/test.sh runs it through ctest. The folders
# mirror the source tree one to one (tests/core/io tests core/io, tests/server
# tests server/, ...); oracle/, support/, bench/, fuzz/, install/ and
# sanitizers/ hold what the tests themselves need.
include(GoogleTest)

# clawplan_add_test(NAME src...): one GoogleTest executable linked against
# the core (internal headers included) and the brute-force oracle; every
# TEST becomes a ctest case.
function(clawplan_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE clawplan_core_internal clawplan_oracle
                        GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    CLAWPLAN_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    CLAWPLAN_SAMPLE_DIR="${PROJECT_SOURCE_DIR}/deploy/sample")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# The literal O(n^4) reading of the spec: the oracle every fast path must
# match exactly. It lives in the test tree on purpose.
add_library(clawplan_oracle STATIC oracle/brute_force_discriminator.cc)
target_include_directories(clawplan_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(clawplan_oracle PUBLIC clawplan_core_internal)
target_compile_options(clawplan_oracle PRIVATE -O2)

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(calibration)
add_subdirectory(proto)
add_subdirectory(flags)
add_subdirectory(server)
add_subdirectory(client)
add_subdirectory(cli)
add_subdirectory(robot)
add_subdirectory(install)
add_subdirectory(deploy)
if(CLAWPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
