find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)
file(GLOB LANEPLAN_PROPTEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_prop.cpp)
if(LANEPLAN_PROPTEST_SOURCES)
  add_executable(laneplan_proptests ${LANEPLAN_PROPTEST_SOURCES})
  target_link_libraries(laneplan_proptests PRIVATE laneplan::laneplan GTest::gtest GTest::gtest_main
                                                   rapidcheck)
  target_include_directories(laneplan_proptests PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(laneplan_proptests PRIVATE LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # 500 random garages per property under ctest (RapidCheck defaults to 100);
  # run laneplan_proptests directly with RC_PARAMS to choose otherwise.
  gtest_discover_tests(laneplan_proptests DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 900 LABELS property ENVIRONMENT "RC_PARAMS=max_success=500")
endif()
