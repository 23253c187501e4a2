cmake_minimum_required(VERSION 3.25)
project(clawplan VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(CLAWPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CLAWPLAN_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(CLAWPLAN_TESTS_USE_PCL "Cross-check the PCD reader against files PCL writes" ON)
option(CLAWPLAN_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang-14 only; see deploy/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Fuzz builds (deploy/fuzz.sh): every line of project code gets ASan + UBSan
# and libFuzzer's coverage instrumentation; the targets in tests/fuzz link
# the libFuzzer driver (-fsanitize=fuzzer).
if(CLAWPLAN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CLAWPLAN_BUILD_FUZZERS needs clang (CC=clang-14 CXX=clang++-14)")
  endif()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

include(GNUInstallDirs)
include(cmake/ClawplanTargets.cmake)

# The products' executables (grasp_server, grasp_client, claw_adapter,
# sim_claw) land in <build>/bin; test executables stay beside their folder.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# One folder a product (README.md, "Layout"):
add_subdirectory(core)      # clawplan::core, the geometry library (no gRPC)
add_subdirectory(proto)     # grasp.v1 and its codecs (clawplan::proto, clawplan::api)
add_subdirectory(flags)     # the command-line flags library of every tool
add_subdirectory(server)    # grasp_server, the gRPC service
add_subdirectory(client)    # clawplan::client, the C++ client library
add_subdirectory(cli)       # grasp_client, the reference command-line tool
add_subdirectory(robot)     # claw driver, controller, adapter and the simulated claw
unset(CMAKE_RUNTIME_OUTPUT_DIRECTORY)

include(cmake/ClawplanInstall.cmake)

if(CLAWPLAN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# libFuzzer targets (tests/fuzz/README.md). Configure a separate build with
# CC=clang-14 CXX=clang++-14 -DCLAWPLAN_BUILD_FUZZERS=ON, or use deploy/fuzz.sh.
if(CLAWPLAN_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
