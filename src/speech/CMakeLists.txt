file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_speech STATIC ${sources})
target_link_libraries(omokage_speech PUBLIC omokage_util yaml-cpp PkgConfig::ESPEAK PkgConfig::LIBAV)
