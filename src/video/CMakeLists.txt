file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_video STATIC ${sources})
target_link_libraries(omokage_video PUBLIC omokage_util PkgConfig::LIBAV)
