file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_synthetic STATIC ${sources})
target_link_libraries(omokage_synthetic PUBLIC omokage_actor omokage_engine omokage_geometry omokage_util)
