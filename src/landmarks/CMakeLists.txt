file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_landmarks STATIC ${sources})
target_link_libraries(omokage_landmarks PUBLIC omokage_actor omokage_geometry omokage_texture omokage_util dlib::dlib)
