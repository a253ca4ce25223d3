# bench_align: phoneme-boundary error and speed of aligning a transcript to a recording
# made by another espeak-ng voice, with white noise (docs/performance.md, "Alignment").
add_executable(bench_align bench_align.cpp)
target_link_libraries(bench_align PRIVATE omokage_speech)
# Its takes are the alignment tests' (tests/speech/recorded_take.h).
target_include_directories(bench_align PRIVATE ${PROJECT_SOURCE_DIR}/tests/speech)
