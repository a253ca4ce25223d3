file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_render STATIC ${sources})
target_link_libraries(omokage_render PUBLIC omokage_timeline omokage_video)
