file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_engine STATIC ${sources})
target_link_libraries(omokage_engine PUBLIC omokage_actor omokage_geometry omokage_texture omokage_util)
