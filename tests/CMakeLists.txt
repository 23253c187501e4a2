# The whole test suite; ./deploy/test.sh runs it through ctest.
include(GoogleTest)

# clawplan_add_test(NAME src...): one GoogleTest executable linked against
# the core and the brute-force oracle; every TEST becomes a ctest case.
function(clawplan_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE clawplan_core clawplan_oracle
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
target_link_libraries(clawplan_oracle PUBLIC clawplan_core)
target_compile_options(clawplan_oracle PRIVATE -O2)

add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(profile)
add_subdirectory(roughness)
add_subdirectory(resample)
add_subdirectory(cli)

if(CLAWPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(output)
add_subdirectory(client)
add_subdirectory(service)
add_subdirectory(claw)
add_subdirectory(claw_control)
add_subdirectory(claw_driver)
add_subdirectory(adapter)
add_subdirectory(tiling)
add_subdirectory(api)
add_subdirectory(deploy)
