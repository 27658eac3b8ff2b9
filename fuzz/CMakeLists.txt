# libFuzzer harnesses of the readers (docs/reliability.md; fuzz/run.sh runs them). Configure
# with clang, -DALLGRASP_FUZZ=ON -DALLGRASP_SANITIZE=address,undefined: the library is then
# built with the fuzzer's coverage instrumentation too (the top-level CMakeLists adds it).
foreach(harness minibex hand_yaml grasp_yaml checkpoint robot_description)
  add_executable(${harness}_fuzzer ${harness}_fuzzer.cpp)
  target_compile_options(${harness}_fuzzer PRIVATE ${ALLGRASP_WARNINGS})
  target_link_libraries(${harness}_fuzzer PRIVATE allgrasp_core)
  target_link_options(${harness}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${harness}_fuzzer PRIVATE ALLGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
add_custom_target(fuzzers DEPENDS minibex_fuzzer hand_yaml_fuzzer grasp_yaml_fuzzer
                                  checkpoint_fuzzer robot_description_fuzzer)
