# bench_lipsync: lip sync heard in recordings without timing (docs/performance.md, "Lip sync
# from a recording"): espeak-ng takes with known phoneme times, and Debian's real ones.
add_executable(bench_lipsync bench_lipsync.cpp)
target_link_libraries(bench_lipsync PRIVATE omokage_speech)
# The correlation it reports is the one the lip-sync tests assert on.
target_include_directories(bench_lipsync PRIVATE ${PROJECT_SOURCE_DIR}/tests/speech)
