file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_geometry STATIC ${sources})
target_link_libraries(omokage_geometry PUBLIC omokage_util Eigen3::Eigen)
