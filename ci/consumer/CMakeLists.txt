# A project that uses laneplan as a user's navigation stack would: through an
# installed package (find_package, the default) or, with
# -DLANEPLAN_SOURCE=<laneplan source folder>, as a subproject (add_subdirectory).
# ci/test builds and runs both.
cmake_minimum_required(VERSION 3.21)
project(laneplan_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(LANEPLAN_SOURCE "" CACHE PATH "laneplan's source folder: use it as a subproject")
if(LANEPLAN_SOURCE)
  add_subdirectory(${LANEPLAN_SOURCE} laneplan)
else()
  find_package(laneplan 0.1 REQUIRED)
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE laneplan::laneplan laneplan::demo)
