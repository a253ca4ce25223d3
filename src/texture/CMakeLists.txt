file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_texture STATIC ${sources})
target_link_libraries(omokage_texture PUBLIC omokage_geometry omokage_util ${OpenCV_LIBS} Threads::Threads)
target_include_directories(omokage_texture PUBLIC ${OpenCV_INCLUDE_DIRS})
# The vector and portable paths must round alike to the bit; AVX-512 brings FMA, whose
# fused a * x + b would round differently from the portable path's.
set_source_files_properties(composite.cpp span_kernel.cpp warp.cpp span_kernel_avx2.cpp
                            span_kernel_avx512.cpp
                            PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
