add_library(omokage_util STATIC error.cpp did_you_mean.cpp)
target_include_directories(omokage_util PUBLIC ${PROJECT_SOURCE_DIR}/src)
