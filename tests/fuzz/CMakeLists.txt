# libFuzzer targets (clang only): `cmake --preset asan-ubsan` (RECUR_FUZZ=ON), then
# tools/run-fuzzers.sh. The same build runs the unit tests under the sanitizers.
if(NOT RECUR_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RECUR_FUZZ needs clang++ (the asan-ubsan preset sets it)")
endif()
set(recur_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
# Coverage feedback needs the instrumented libraries, not only the harness.
foreach(lib recur_base recur_lang recur_model recur_model_build recur_solve recur_logic
    recur_scenario)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE ${recur_fuzz_flags})
  endif()
endforeach()
foreach(name lang_fuzzer props_fuzzer)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE recur_logic)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
# The scenario reader, the generators and the simulator; the front end checks what they write.
add_executable(scenario_fuzzer scenario_fuzzer.cpp)
target_link_libraries(scenario_fuzzer PRIVATE recur_scenario recur_lang)
target_compile_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(scenario_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
