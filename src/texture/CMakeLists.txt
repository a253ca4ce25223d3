file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_texture STATIC ${sources})
target_link_libraries(omokage_texture PUBLIC omokage_geometry ${OpenCV_LIBS} Threads::Threads)
target_include_directories(omokage_texture PUBLIC ${OpenCV_INCLUDE_DIRS})
