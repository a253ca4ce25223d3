file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_timeline STATIC ${sources})
target_link_libraries(omokage_timeline PUBLIC omokage_synthetic omokage_speech yaml-cpp)
