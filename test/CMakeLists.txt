find_package(GTest REQUIRED)
include(GoogleTest)
# COIN-OR CBC for the exact lane-tour oracle (rpp_exact_oracle.hpp). An imported
# target's include directories are system ones, so its headers do not warn.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LANEPLAN_CBC REQUIRED IMPORTED_TARGET cbc osi-clp)
# One executable for all unit tests keeps link time low on 2 cores. The test
# files sit in the folder of the stage they test (test/<stage>/, as src/); the
# helpers they share in test/ itself.
# LANEPLAN_TEST_GLOBS narrows the set while developing (e.g. "planner_test.cpp"),
# each glob matched in every folder of test/.
set(LANEPLAN_TEST_GLOBS "*_test.cpp" CACHE STRING "Unit test files to build (globs)")
set(_globs)
foreach(g ${LANEPLAN_TEST_GLOBS})
  list(APPEND _globs ${CMAKE_CURRENT_SOURCE_DIR}/${g})
endforeach()
file(GLOB_RECURSE LANEPLAN_TEST_SOURCES CONFIGURE_DEPENDS ${_globs})
if(NOT LANEPLAN_TEST_SOURCES)
  return()
endif()
add_executable(laneplan_tests ${LANEPLAN_TEST_SOURCES})
target_link_libraries(laneplan_tests PRIVATE laneplan::demo GTest::gtest GTest::gtest_main
                                             nlohmann_json::nlohmann_json PkgConfig::LANEPLAN_CBC)
target_include_directories(laneplan_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(laneplan_tests PRIVATE
  LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  LANEPLAN_CLI="$<TARGET_FILE:laneplan_cli>")
# Under the sanitizers a few heavy unit tests run fewer of their cases (the
# release run has them all): they look for memory and UB errors there
# (area_sweep_test's parked-car garages, clearance_test's copies, request_test's
# closures).
if(LANEPLAN_SANITIZE OR LANEPLAN_TSAN)
  target_compile_definitions(laneplan_tests PRIVATE LANEPLAN_SANITIZED=1)
endif()
add_dependencies(laneplan_tests laneplan_cli)
# Compiled in batches of eight files (a unity build): the headers every test file
# reads (gtest, the library's) are parsed, and their inline code compiled, once a
# batch instead of once a file. So the files keep their file-local names apart;
# what several of them need lives in test/*.hpp.
set_target_properties(laneplan_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
# The CBC oracle's test on its own: only it reads COIN's headers, and the batches
# of the other files stay as they were (file-local names apart within each).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/cover/rpp_exact_oracle_test.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The tests' own code at -O1 in Release (the library and the CLI under test stay at
# -O3): it compiles in two thirds of the time, and what it runs is the library's.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(laneplan_tests PRIVATE -O1)
endif()
laneplan_warnings(laneplan_tests)
gtest_discover_tests(laneplan_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
