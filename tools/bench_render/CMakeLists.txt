# bench_render: wall time of `omokage render` against libx264 alone on the same frames,
# and peak memory of a short against a long render.
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE omokage_video)
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(bench_render PRIVATE OMOKAGE_BINARY="$<TARGET_FILE:omokage>")
add_dependencies(bench_render omokage)
