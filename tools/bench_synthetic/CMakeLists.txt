# The synthetic actor's cost: one true render, and the whole built-in actor from the
# photo cache and without it.
add_executable(bench_synthetic bench_synthetic.cpp)
target_link_libraries(bench_synthetic PRIVATE omokage_synthetic benchmark::benchmark)
