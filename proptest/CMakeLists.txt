find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)
# COIN-OR CBC for the exact lane-tour oracle (test/rpp_exact_oracle.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LANEPLAN_CBC REQUIRED IMPORTED_TARGET cbc osi-clp)
# One binary per *_prop.cpp, each with its own number of random cases
# (LANEPLAN_PROP_CASES, read by main.cpp; RapidCheck's default is 100), times the
# environment's LANEPLAN_PROPTEST_SCALE at run time; RC_PARAMS="max_success=N" overrides.
set(LANEPLAN_PROP_SUCCESS_planner 500)
set(LANEPLAN_PROP_SUCCESS_intersection 150)  # whole-map flood fills: ~0.4 s a case
set(LANEPLAN_PROP_SUCCESS_drivable 300)
# Under the sanitizers the properties look for memory and UB errors, not for
# breadth (the release run has that): a part of the cases, at 4-5x the time. An
# eighth, and less for the heaviest, whose cases are whole-map flood fills
# (intersection) or many plans a garage (planner, metamorphic).
set(LANEPLAN_PROP_SANITIZED_DIVISOR_intersection 32)
set(LANEPLAN_PROP_SANITIZED_DIVISOR_planner 16)
set(LANEPLAN_PROP_SANITIZED_DIVISOR_metamorphic 16)
file(GLOB LANEPLAN_PROPTEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_prop.cpp)
foreach(src ${LANEPLAN_PROPTEST_SOURCES})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_prop$" "" key ${stem})
  set(success ${LANEPLAN_PROP_SUCCESS_${key}})
  if(NOT success)
    set(success 100)
  endif()
  # Their full number under ASan: LANEPLAN_PROPTEST_SCALE=<divisor> ctest --preset
  # asan -L property (docs/testing.md).
  if(LANEPLAN_SANITIZE)
    set(divisor ${LANEPLAN_PROP_SANITIZED_DIVISOR_${key}})
    if(NOT divisor)
      set(divisor 8)
    endif()
    math(EXPR success "(${success} + ${divisor} - 1) / ${divisor}")
  endif()
  set(target laneplan_${key}_proptests)
  add_executable(${target} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  target_link_libraries(${target} PRIVATE laneplan::demo GTest::gtest rapidcheck)
  if(key STREQUAL "coverage")
    target_link_libraries(${target} PRIVATE PkgConfig::LANEPLAN_CBC)
  endif()
  # src/ for internals, test/ for checks shared with the unit tests.
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/test)
  laneplan_warnings(${target})
  target_compile_definitions(${target} PRIVATE LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                LANEPLAN_PROP_CASES=${success})
  # A run scaled up with LANEPLAN_PROPTEST_SCALE runs the binary directly: no timeout.
  # COST: ctest -j starts the long properties first, so no core idles at the end
  # waiting for one of them (a fresh clone has no timing data to order by).
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 1500 LABELS property COST 1000)
endforeach()
