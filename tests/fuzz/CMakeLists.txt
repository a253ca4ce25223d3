# libFuzzer harnesses for every reader of user files (tools/fuzz.sh builds and runs
# them). Configured only with OMOKAGE_FUZZ=ON and clang, which turns on the fuzzer's
# coverage instrumentation and AddressSanitizer + UndefinedBehaviorSanitizer for all
# of omokage's code (top-level CMakeLists.txt).
function(omokage_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

omokage_fuzzer(timeline omokage_timeline)
omokage_fuzzer(actor omokage_actor)
omokage_fuzzer(pts omokage_actor)
omokage_fuzzer(mesh omokage_actor)
omokage_fuzzer(timing omokage_speech)
omokage_fuzzer(wav omokage_speech)
omokage_fuzzer(audio omokage_speech)
