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

option(LANEPLAN_BUILD_TESTS "Build unit and property tests" ON)
option(LANEPLAN_BUILD_BENCH "Build benchmarks" ON)
option(LANEPLAN_BUILD_FUZZERS "Build libFuzzer targets (clang only)" OFF)
option(LANEPLAN_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

if(LANEPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# CGAL's target adds -frounding-math. CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE keeps
# the asan/debug presets quiet.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(Boost 1.70 REQUIRED COMPONENTS graph)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(laneplan
  src/types.cpp
  src/error.cpp
  src/map_options.cpp
  src/io_diagnostics.cpp
  src/io_manifest.cpp
  src/io_semantic.cpp
  src/io_occupancy.cpp
  src/io_load.cpp
  src/io_write.cpp
  src/raster.cpp
  src/geometry_check.cpp
  src/semantic_map.cpp
  src/road_network.cpp
  src/static_layer.cpp
  src/potential_map.cpp
  src/boundary_crossings.cpp
  src/map.cpp
  src/planner.cpp
  src/metrics.cpp
  src/grid_search.cpp
  src/grid_cache.cpp
  src/grid_path.cpp
  src/garage.cpp
  src/output_json.cpp
  src/output_svg.cpp
  src/output_image.cpp
  src/validate.cpp
  src/sampling.cpp
)
add_library(laneplan::laneplan ALIAS laneplan)
# include/laneplan/version.hpp, from the project version.
configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/laneplan/version.hpp @ONLY)
target_include_directories(laneplan
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(laneplan PRIVATE CGAL::CGAL Boost::graph Eigen3::Eigen
                                       nlohmann_json::nlohmann_json yaml-cpp)
target_compile_options(laneplan PRIVATE -Wall -Wextra)
set_target_properties(laneplan PROPERTIES POSITION_INDEPENDENT_CODE ON)

find_package(CLI11 2.0 REQUIRED CONFIG)
add_executable(laneplan_cli src/cli/main.cpp)
set_target_properties(laneplan_cli PROPERTIES OUTPUT_NAME laneplan)
target_link_libraries(laneplan_cli PRIVATE laneplan::laneplan CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(laneplan_cli PRIVATE -Wall -Wextra)

# Tools that make data/ (the demo garage); not installed.
add_executable(laneplan_make_garage src/tools/make_garage.cpp)
target_link_libraries(laneplan_make_garage PRIVATE laneplan::laneplan)

include(GNUInstallDirs)
install(TARGETS laneplan laneplan_cli EXPORT laneplanTargets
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
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/laneplan)

if(LANEPLAN_BUILD_TESTS OR LANEPLAN_BUILD_FUZZERS)
  enable_testing()
endif()
if(LANEPLAN_BUILD_TESTS)
  add_subdirectory(test)
  add_subdirectory(proptest)
endif()
add_subdirectory(fuzz)
if(LANEPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
