file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_render STATIC ${sources})
target_link_libraries(omokage_render PUBLIC omokage_actor omokage_engine omokage_speech omokage_synthetic omokage_timeline
                      omokage_util omokage_video)
