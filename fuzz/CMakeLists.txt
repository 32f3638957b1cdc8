# libFuzzer targets (docs/testing.md, "Fuzzing"): one per input format, each linked with the
# instrumented library. Configured by the top-level option BTCHECK_FUZZ (clang only);
# tools/fuzz-smoke.sh builds and runs them.
set(BTCHECK_FUZZ_TARGETS tree_xml domain_json pddl bddl besim_task llm_answer codebt_rules
                         score_rows plan_file script)
add_custom_target(btcheck_fuzzers)
foreach(name IN LISTS BTCHECK_FUZZ_TARGETS)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE ${BTCHECK_WARNINGS} ${BTCHECK_FUZZ_FLAGS})
  target_compile_definitions(fuzz_${name} PRIVATE BTCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE btcheck_lib)
  add_dependencies(btcheck_fuzzers fuzz_${name})
endforeach()
target_link_libraries(fuzz_codebt_rules PRIVATE Python3::Python)
