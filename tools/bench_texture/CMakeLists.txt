# Texture synthesis speed: our scanline warper against per-triangle cv::warpAffine.
add_executable(bench_texture bench_texture.cpp)
target_link_libraries(bench_texture PRIVATE omokage_texture benchmark::benchmark)
