# libpng, TurboJPEG and libexif read and write image files (image_file.cpp).
pkg_check_modules(IMAGE_FILES REQUIRED IMPORTED_TARGET libpng libturbojpeg libexif)
add_library(omokage_util STATIC error.cpp did_you_mean.cpp file_name.cpp image_file.cpp input_file.cpp
            interrupt.cpp output_guard.cpp parallel_for.cpp printable.cpp run_together.cpp
            sound.cpp temp_file.cpp yaml_keys.cpp)
target_include_directories(omokage_util PUBLIC ${PROJECT_SOURCE_DIR}/src ${OpenCV_INCLUDE_DIRS})
target_link_libraries(omokage_util PUBLIC opencv_core Threads::Threads yaml-cpp
                      PRIVATE PkgConfig::IMAGE_FILES)
