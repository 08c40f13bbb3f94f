find_package(benchmark REQUIRED)
file(GLOB LANEPLAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${LANEPLAN_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE laneplan::demo benchmark::benchmark)
  laneplan_warnings(${name})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()

# --- Baselines and the experiments of Sec. IV ---------------------------------
# The baseline planners use only the public headers (include/laneplan/), so they link
# laneplan::laneplan but do not see src/.
add_library(laneplan_baselines STATIC
  baselines/common.cpp
  baselines/lane_distance.cpp
  baselines/grid_dijkstra.cpp
  baselines/dubins.cpp
  baselines/hybrid_astar.cpp
  baselines/ours.cpp
)
target_include_directories(laneplan_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(laneplan_baselines PUBLIC laneplan::demo)
laneplan_warnings(laneplan_baselines)

find_package(CLI11 2.0 REQUIRED CONFIG)
add_executable(experiments experiments.cpp)
target_link_libraries(experiments PRIVATE laneplan_baselines CLI11::CLI11)
laneplan_warnings(experiments)
target_compile_definitions(experiments PRIVATE LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

find_package(GTest QUIET)
if(GTest_FOUND)
  add_executable(baselines_test baselines_test.cpp)
  target_link_libraries(baselines_test PRIVATE laneplan_baselines GTest::gtest GTest::gtest_main)
  laneplan_warnings(baselines_test)
  target_compile_definitions(baselines_test PRIVATE LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME baselines_test COMMAND baselines_test)
  set_tests_properties(baselines_test PROPERTIES TIMEOUT 120)
endif()

# Case 1 detours: plan length over the free-space shortest path, per mapping rule.
add_executable(detour detour.cpp)
target_link_libraries(detour PRIVATE laneplan_baselines CLI11::CLI11)
laneplan_warnings(detour)
target_compile_definitions(detour PRIVATE LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The on-lane joins inside intersections against the paper's Case 2.
add_executable(on_lane on_lane.cpp)
target_link_libraries(on_lane PRIVATE laneplan::demo)
laneplan_warnings(on_lane)
target_compile_definitions(on_lane PRIVATE LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The reference line (PlannerOptions::smooth): docs/smoothing_demo.svg, and the
# numbers of docs/planning.md "Smoothing" (--measure); calls src/plan/smoothing.hpp.
add_executable(smooth_picture smooth_picture.cpp)
target_link_libraries(smooth_picture PRIVATE laneplan::demo)
target_include_directories(smooth_picture PRIVATE ${PROJECT_SOURCE_DIR}/src)
laneplan_warnings(smooth_picture)
target_compile_definitions(smooth_picture PRIVATE LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The demo garage turned, moved and mirrored: the table of docs/testing.md.
add_executable(turned turned.cpp)
target_link_libraries(turned PRIVATE laneplan::demo)
laneplan_warnings(turned)
target_compile_definitions(turned PRIVATE LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The drivable line (PlannerOptions::min_turn_radius): the figures of
# docs/performance.md "Drivable line" and docs/drivable_demo.svg.
add_executable(drivable drivable.cpp)
target_link_libraries(drivable PRIVATE laneplan::demo)
laneplan_warnings(drivable)
target_compile_definitions(drivable PRIVATE LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The continuous solvers against the drivable line's construction (docs/design.md
# §3.11): built only where NLopt and Ipopt are installed; not part of ci/.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LANEPLAN_NLP QUIET IMPORTED_TARGET nlopt ipopt)
endif()
if(LANEPLAN_NLP_FOUND)
  add_executable(solver_compare solver_compare.cpp)
  target_link_libraries(solver_compare PRIVATE laneplan::demo PkgConfig::LANEPLAN_NLP)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  target_link_libraries(solver_compare PRIVATE Eigen3::Eigen)
  laneplan_warnings(solver_compare)
  target_compile_definitions(solver_compare PRIVATE LANEPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
