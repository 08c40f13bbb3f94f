# Each fuzz/fuzz_<name>.cpp defines LLVMFuzzerTestOneInput.
# With LANEPLAN_BUILD_FUZZERS (clang): a libFuzzer binary with address+undefined
# sanitizers. Otherwise, with tests on: the same code linked to replay_main.cpp and
# registered as a CTest test that replays fuzz/corpus/<name>/ (like fmt's
# FMT_FUZZ_LINKMAIN), so gcc builds run the corpus too. laneplan::demo brings
# laneplan::laneplan and the demo garage (fuzz_request plans on a small one).
file(GLOB LANEPLAN_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${LANEPLAN_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "fuzz_" "" short ${name})
  if(LANEPLAN_BUILD_FUZZERS)
    add_executable(${name} ${src})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE laneplan::demo)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    laneplan_warnings(${name})
  elseif(LANEPLAN_BUILD_TESTS)
    add_executable(${name}_replay ${src} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE laneplan::demo)
    target_include_directories(${name}_replay PRIVATE ${PROJECT_SOURCE_DIR}/src)
    laneplan_warnings(${name}_replay)
    add_test(NAME fuzz_replay.${short}
             COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${short})
    set_tests_properties(fuzz_replay.${short} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endforeach()
