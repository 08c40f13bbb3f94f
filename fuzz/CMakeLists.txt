# Each fuzz/fuzz_<name>.cpp defines LLVMFuzzerTestOneInput; it is compiled once
# (an object library) and linked twice:
# - with LANEPLAN_BUILD_FUZZERS (clang): fuzz_<name>, a libFuzzer binary;
# - with tests on: fuzz_<name>_replay, the same code linked to replay_main.cpp, which
#   CTest runs over fuzz/corpus/<name>/ (fuzz_replay.<name>) and over the inputs that
#   once crashed, fuzz/regressions/<name>/ (fuzz_regressions.<name>), in every build,
#   gcc's too (like fmt's FMT_FUZZ_LINKMAIN).
# laneplan::demo brings laneplan::laneplan and the demo garage; fuzz_cli_args also
# needs the command line (laneplan_cli_commands).
set(LANEPLAN_FUZZ_LIBS_cli_args laneplan_cli_commands)
file(GLOB LANEPLAN_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
# A new regressions folder or file re-runs the configure step, which registers it.
file(GLOB LANEPLAN_FUZZ_REGRESSIONS CONFIGURE_DEPENDS LIST_DIRECTORIES true
     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*/*)

# FuzzedDataProvider.h comes with clang. gcc gets a copy of that one header, not
# clang's include folder (which has clang's own stddef.h and intrinsics).
set(LANEPLAN_PROVIDER_DIR "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  set(LANEPLAN_PROVIDER_FOUND TRUE)
else()
  file(GLOB _providers /usr/lib/llvm-*/lib/clang/*/include/fuzzer/FuzzedDataProvider.h)
  if(_providers)
    list(GET _providers 0 _provider)
    set(LANEPLAN_PROVIDER_DIR ${CMAKE_CURRENT_BINARY_DIR}/provider)
    configure_file(${_provider} ${LANEPLAN_PROVIDER_DIR}/fuzzer/FuzzedDataProvider.h COPYONLY)
    set(LANEPLAN_PROVIDER_FOUND TRUE)
  else()
    set(LANEPLAN_PROVIDER_FOUND FALSE)
  endif()
endif()

foreach(src ${LANEPLAN_FUZZ_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "fuzz_" "" short ${name})
  if(NOT LANEPLAN_BUILD_FUZZERS AND NOT LANEPLAN_BUILD_TESTS)
    continue()
  endif()
  file(STRINGS ${src} _uses_provider REGEX "FuzzedDataProvider.h")
  if(_uses_provider AND NOT LANEPLAN_PROVIDER_FOUND)
    message(STATUS "laneplan: ${name} skipped: fuzzer/FuzzedDataProvider.h not found (install clang)")
    continue()
  endif()
  add_library(${name}_obj OBJECT ${src})
  target_link_libraries(${name}_obj PRIVATE laneplan::demo ${LANEPLAN_FUZZ_LIBS_${short}})
  target_include_directories(${name}_obj PRIVATE ${PROJECT_SOURCE_DIR}/src)
  if(LANEPLAN_PROVIDER_DIR)
    target_include_directories(${name}_obj SYSTEM PRIVATE ${LANEPLAN_PROVIDER_DIR})
  endif()
  laneplan_warnings(${name}_obj)
  if(LANEPLAN_BUILD_FUZZERS)
    add_executable(${name} $<TARGET_OBJECTS:${name}_obj>)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${name} PRIVATE laneplan::demo ${LANEPLAN_FUZZ_LIBS_${short}})
  endif()
  if(LANEPLAN_BUILD_TESTS)
    add_executable(${name}_replay $<TARGET_OBJECTS:${name}_obj> replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE laneplan::demo ${LANEPLAN_FUZZ_LIBS_${short}})
    laneplan_warnings(${name}_replay)
    add_test(NAME fuzz_replay.${short}
             COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${short})
    set_tests_properties(fuzz_replay.${short} PROPERTIES LABELS fuzz TIMEOUT 300)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${short})
      add_test(NAME fuzz_regressions.${short}
               COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${short})
      set_tests_properties(fuzz_regressions.${short} PROPERTIES LABELS fuzz TIMEOUT 300)
    endif()
  endif()
endforeach()
