# libpng, TurboJPEG and libexif read and write image files (image_file.cpp).
pkg_check_modules(IMAGE_FILES REQUIRED IMPORTED_TARGET libpng libturbojpeg libexif)
file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_util STATIC ${sources})
target_include_directories(omokage_util PUBLIC ${PROJECT_SOURCE_DIR}/src ${OpenCV_INCLUDE_DIRS})
# libav*: libav_handles.h, shared by the stages that read or write audio and video.
target_link_libraries(omokage_util PUBLIC opencv_core Eigen3::Eigen Threads::Threads yaml-cpp
                      PkgConfig::LIBAV PRIVATE PkgConfig::IMAGE_FILES)
