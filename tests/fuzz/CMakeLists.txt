# libFuzzer targets, one per parser. With APART_FUZZ=ON (scripts/sanitize.sh: clang, ASan and
# UBSan) they are fuzzers; otherwise each is linked with replay_main.cpp and replays the inputs
# kept in regressions/<target>/ (crashes fuzzing found, and hand-made hard cases) as a test.
set(APART_FUZZ_TARGETS fuzz_assembly_yaml fuzz_mesh fuzz_precedence fuzz_config fuzz_plan_json fuzz_tools_directions fuzz_writers)
if(APART_WITH_STEP)
  list(APPEND APART_FUZZ_TARGETS fuzz_step)
endif()
foreach(target ${APART_FUZZ_TARGETS})
  if(APART_FUZZ)
    add_executable(${target} ${target}.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} ${target}.cpp replay_main.cpp)
    add_test(NAME fuzz.regressions.${target} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target}
             ${CMAKE_CURRENT_SOURCE_DIR}/../tools/bad)
  endif()
  target_link_libraries(${target} PRIVATE apart_experiments apart_pipeline)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
# The writers' target reads CSV back with libcsv, and writes exploded views and DOT.
target_link_libraries(fuzz_writers PRIVATE apart_reports apart_precedence ${CSV_LIBRARY})
target_include_directories(fuzz_writers PRIVATE ${CSV_INCLUDE_DIR})
if(APART_WITH_STEP)
  target_link_libraries(fuzz_step PRIVATE apart_step)
endif()
