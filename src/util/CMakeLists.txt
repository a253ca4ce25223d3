# libpng, TurboJPEG and libexif read and write image files (image_file.cpp).
pkg_check_modules(IMAGE_FILES REQUIRED IMPORTED_TARGET libpng libturbojpeg libexif)
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_util STATIC ${sources})
target_include_directories(omokage_util PUBLIC ${PROJECT_SOURCE_DIR}/src ${OpenCV_INCLUDE_DIRS})
target_link_libraries(omokage_util PUBLIC opencv_core Eigen3::Eigen Threads::Threads yaml-cpp
                      PRIVATE PkgConfig::IMAGE_FILES)
