file(GLOB sources CONFIGURE_DEPENDS *.cpp)
add_library(omokage_speech STATIC ${sources})
# libav*: recorded lines in any audio file (audio_file.cpp), and the FFT of the features
# that align a recording to its text (mfcc.cpp). PocketSphinx: the phonemes of a
# recording given without timing (phoneme_recognition.cpp).
target_link_libraries(omokage_speech PUBLIC omokage_util yaml-cpp PkgConfig::ESPEAK PkgConfig::LIBAV
  pocketsphinx_sphinxbase)
