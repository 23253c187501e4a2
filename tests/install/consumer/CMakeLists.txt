# An outside project that uses clawplan the way a lab's own tool would:
# find_package(clawplan) against an installed tree, the core and the client
# library linked. Built and run by tests/install/install_test.sh.
cmake_minimum_required(VERSION 3.25)
project(clawplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(clawplan 0.1 CONFIG REQUIRED)
add_executable(consumer consumer.cc)
target_link_libraries(consumer PRIVATE clawplan::core clawplan::client)
