file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_actor STATIC ${sources})
target_link_libraries(omokage_actor PUBLIC omokage_geometry omokage_util yaml-cpp)
