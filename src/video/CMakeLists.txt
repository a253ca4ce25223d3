file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_video STATIC ${sources})
target_link_libraries(omokage_video PUBLIC omokage_util PkgConfig::LIBAV)
# The AAC writer (audio_stream.cpp) comes with the speech work; until it exists the
# MP4 writer is video-only.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/audio_stream.cpp)
  target_compile_definitions(omokage_video PRIVATE OMOKAGE_HAS_AUDIO_STREAM=1)
endif()
