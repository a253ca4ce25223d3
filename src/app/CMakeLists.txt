file(GLOB sources CONFIGURE_DEPENDS *.cpp)
list(FILTER sources EXCLUDE REGEX ".*/main\\.cpp$")
add_library(omokage_app STATIC ${sources})
target_link_libraries(omokage_app PUBLIC omokage_actor omokage_engine omokage_geometry omokage_landmarks omokage_render
                      omokage_speech omokage_synthetic omokage_timeline omokage_util omokage_video)
add_executable(omokage main.cpp)
target_link_libraries(omokage PRIVATE omokage_app)
set_target_properties(omokage PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
