# libFuzzer targets (issue 19): one per reader of untrusted text. Built only with
# -DTRAJLAB_FUZZ=ON and clang (scripts/fuzz.sh makes that tree, build/fuzz); every object of
# that tree is compiled with -fsanitize=fuzzer-no-link,address,undefined (top CMakeLists.txt).
# Seed corpora: tests/fuzz/corpus/<target>/, written by hand.
set(TRAJLAB_FUZZ_TARGETS)
function(trajlab_add_fuzzer name)
  add_executable(${name} ${name}.cc)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARGN})
  list(APPEND TRAJLAB_FUZZ_TARGETS ${name})
  set(TRAJLAB_FUZZ_TARGETS ${TRAJLAB_FUZZ_TARGETS} PARENT_SCOPE)
endfunction()

trajlab_add_fuzzer(fuzz_pgm trajlab_core)
trajlab_add_fuzzer(fuzz_ros_yaml trajlab_core)
trajlab_add_fuzzer(fuzz_movingai_map trajlab_core)
trajlab_add_fuzzer(fuzz_movingai_scen trajlab_core)
trajlab_add_fuzzer(fuzz_qps trajlab_qp)
trajlab_add_fuzzer(fuzz_qp_json trajlab_qp)
trajlab_add_fuzzer(fuzz_pipeline_config trajlab_pipeline)
trajlab_add_fuzzer(fuzz_suite trajlab_runner)
target_compile_definitions(fuzz_suite PRIVATE
                           TRAJLAB_FUZZ_SUITE_DIR="${PROJECT_SOURCE_DIR}/configs/suites")
add_custom_target(fuzzers DEPENDS ${TRAJLAB_FUZZ_TARGETS})
