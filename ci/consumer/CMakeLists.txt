# A project that uses an installed laneplan through find_package, as a user's
# navigation stack would. Built by ci/test against `cmake --install` output.
cmake_minimum_required(VERSION 3.18)
project(laneplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(laneplan 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE laneplan::laneplan)
