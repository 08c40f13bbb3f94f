cmake_minimum_required(VERSION 3.21)
project(laneplan VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A build type only when laneplan is the top-level project: as a subproject it
# builds the way its parent does.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

# Tests and benchmarks are on for the project itself and off for a parent project.
option(LANEPLAN_BUILD_TESTS "Build unit and property tests" ${PROJECT_IS_TOP_LEVEL})
option(LANEPLAN_BUILD_BENCH "Build benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(LANEPLAN_BUILD_FUZZERS "Build libFuzzer targets (clang, with LANEPLAN_SANITIZE)" OFF)
option(LANEPLAN_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(LANEPLAN_TSAN "Build with ThreadSanitizer (not with LANEPLAN_SANITIZE)" OFF)
option(LANEPLAN_PYTHON "Build the Python module laneplan (pybind11)" OFF)
option(LANEPLAN_WERROR "Treat compiler warnings as errors (CI turns it on)" OFF)

if(LANEPLAN_SANITIZE AND LANEPLAN_TSAN)
  message(FATAL_ERROR "LANEPLAN_SANITIZE and LANEPLAN_TSAN cannot be combined")
endif()
if(LANEPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(LANEPLAN_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
# The fuzzers share the sanitized build with the tests (preset asan): every
# object gets libFuzzer's coverage instrumentation, or the fuzzers would be blind
# to the library they explore; the sanitizer runtime stubs it out in the tests.
if(LANEPLAN_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT LANEPLAN_SANITIZE)
    message(FATAL_ERROR "LANEPLAN_BUILD_FUZZERS needs clang and LANEPLAN_SANITIZE (preset asan)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The project's warnings on one of its own targets (never on a consumer's).
function(laneplan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           $<$<BOOL:${LANEPLAN_WERROR}>:-Werror>)
endfunction()

# CGAL's target adds -frounding-math. CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE keeps
# the asan/debug presets quiet.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(Boost 1.70 REQUIRED COMPONENTS graph)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml 1.9 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(GeographicLib REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# COIN-OR Clp and CBC for the lane tour: its connected lower bound (src/cover/tour_bound.cpp)
# and its exact order on small instances (src/cover/tour_exact.cpp);
# Debian ships it with pkg-config files only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LANEPLAN_COIN REQUIRED IMPORTED_TARGET cbc osi-clp clp)

# The library, by stage; each folder includes only the ones before it:
# core <- io <- map <- grid <- plan <- cover <- output <- batch; import (other formats in and out)
# sits on map.
add_library(laneplan
  src/core/types.cpp
  src/core/error.cpp
  src/core/polygon_ops.cpp
  src/io/diagnostics.cpp
  src/io/manifest.cpp
  src/io/semantic.cpp
  src/io/pgm.cpp
  src/io/map_server.cpp
  src/io/geometry_check.cpp
  src/io/load.cpp
  src/io/write.cpp
  src/io/map_options.cpp
  src/map/raster.cpp
  src/map/semantic_map.cpp
  src/map/road_network.cpp
  src/map/contraction_hierarchy.cpp
  src/map/static_layer.cpp
  src/map/potential_map.cpp
  src/map/boundary_crossings.cpp
  src/map/local_frame.cpp
  src/map/map.cpp
  src/map/validate.cpp
  src/grid/grid_search.cpp
  src/grid/grid_path.cpp
  src/grid/grid_cache.cpp
  src/plan/candidates.cpp
  src/plan/intersection_access.cpp
  src/plan/lane_search.cpp
  src/plan/hierarchy_search.cpp
  src/plan/fallback.cpp
  src/plan/assembly.cpp
  src/plan/query_limits.cpp
  src/plan/smoothing.cpp
  src/plan/dubins.cpp
  src/plan/drivable.cpp
  src/plan/planner.cpp
  src/plan/prepare_grids.cpp
  src/plan/planner_options.cpp
  src/plan/timing.cpp
  src/plan/query_frame.cpp
  src/plan/metrics.cpp
  src/plan/route.cpp
  src/output/json.cpp
  src/output/coverage_json.cpp
  src/output/svg.cpp
  src/output/png.cpp
  src/output/image.cpp
  src/output/picture.cpp
  src/batch/request_json.cpp
  src/batch/batch.cpp
  src/import/nav2_graph.cpp
  src/import/nav2_import.cpp
  src/import/nav2_export.cpp
  src/import/osm_xml.cpp
  src/import/lanelet2_import.cpp
  src/import/import_common.cpp
  src/cover/postman.cpp
  src/cover/tour_bound.cpp
  src/cover/tour_exact.cpp
  src/cover/tour_flow.cpp
  src/cover/lane_tour.cpp
  src/cover/area_sweep.cpp
  src/cover/mission.cpp
  src/cover/result_frame.cpp
)
add_library(laneplan::laneplan ALIAS laneplan)
# CGAL's arrangement iterators (behind the Boolean set operations) downcast face
# pointers in a way UBSan's vptr check flags though it is sound (CGAL issues
# #5241, #9140); only that check is left out, only in the files using them.
set_source_files_properties(src/core/polygon_ops.cpp src/cover/area_sweep.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
# In a unity build (CMAKE_UNITY_BUILD, as ci/test and the sanitized presets
# configure), one translation unit a stage: ci/layering.py reads from an object
# which stage defines a symbol. (The two files above, with an option of their own,
# stay apart.)
get_target_property(_laneplan_sources laneplan SOURCES)
foreach(_src IN LISTS _laneplan_sources)
  if(_src MATCHES "^src/([a-z_]+)/")
    set_source_files_properties(${_src} PROPERTIES UNITY_GROUP ${CMAKE_MATCH_1})
  endif()
endforeach()
set_target_properties(laneplan PROPERTIES UNITY_BUILD_MODE GROUP)
# include/laneplan/version.hpp, from the project version.
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/laneplan/version.hpp @ONLY)
target_include_directories(laneplan
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(laneplan PRIVATE CGAL::CGAL Boost::graph nlohmann_json::nlohmann_json
                                       yaml-cpp pugixml::pugixml GeographicLib::GeographicLib
                                       Eigen3::Eigen PkgConfig::LANEPLAN_COIN)
laneplan_warnings(laneplan)
set_target_properties(laneplan PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The demo garage generator and random query points: for the demo, tests,
# benchmarks and users who want a test map; laneplan::laneplan does not need it.
add_library(laneplan_demo
  src/demo/garage.cpp
  src/demo/sampling.cpp
  src/demo/transform.cpp
)
add_library(laneplan::demo ALIAS laneplan_demo)
target_include_directories(laneplan_demo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(laneplan_demo PUBLIC laneplan::laneplan)
laneplan_warnings(laneplan_demo)
set_target_properties(laneplan_demo PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME demo)

find_package(CLI11 2.0 REQUIRED CONFIG)
# The command line apart from main(): parsing and the commands, for the CLI and
# for fuzz/fuzz_cli_args.cpp; internal, not installed.
add_library(laneplan_cli_commands STATIC
  src/cli/arguments.cpp src/cli/cli_io.cpp src/cli/command_line.cpp src/cli/planner_flags.cpp
  src/cli/plan_command.cpp src/cli/validate_command.cpp src/cli/info_command.cpp
  src/cli/render_command.cpp src/cli/import_command.cpp src/cli/export_command.cpp
  src/cli/batch_command.cpp src/cli/cover_command.cpp)
target_include_directories(laneplan_cli_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(laneplan_cli_commands PUBLIC laneplan::laneplan CLI11::CLI11
                                                   nlohmann_json::nlohmann_json)
laneplan_warnings(laneplan_cli_commands)
add_executable(laneplan_cli src/cli/main.cpp)
set_target_properties(laneplan_cli PROPERTIES OUTPUT_NAME laneplan)
target_link_libraries(laneplan_cli PRIVATE laneplan_cli_commands)
laneplan_warnings(laneplan_cli)

# Tools that make data/ (the demo garage); not installed.
add_executable(laneplan_make_garage src/tools/make_garage.cpp)
target_link_libraries(laneplan_make_garage PRIVATE laneplan::demo)
laneplan_warnings(laneplan_make_garage)

include(GNUInstallDirs)
install(TARGETS laneplan laneplan_demo laneplan_cli EXPORT laneplanTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/laneplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/laneplan/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/laneplan)
install(EXPORT laneplanTargets NAMESPACE laneplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/laneplan)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/laneplanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/laneplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/laneplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/laneplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/laneplanConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/laneplanConfigVersion.cmake
              cmake/FindGeographicLib.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/laneplan)

if(LANEPLAN_BUILD_TESTS OR LANEPLAN_BUILD_FUZZERS)
  enable_testing()
endif()
if(LANEPLAN_BUILD_TESTS)
  add_subdirectory(test)
  add_subdirectory(proptest)
endif()
add_subdirectory(fuzz)
if(LANEPLAN_PYTHON)
  add_subdirectory(python)
endif()
if(LANEPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
