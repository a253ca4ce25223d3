file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_timeline STATIC ${sources})
target_link_libraries(omokage_timeline PUBLIC omokage_engine omokage_geometry omokage_speech omokage_util yaml-cpp)
