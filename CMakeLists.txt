cmake_minimum_required(VERSION 3.22)
project(omokage VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Rebuilds in several build folders share compiled objects when ccache is there.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(OMOKAGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OMOKAGE_BENCHMARKS "Build the benchmark executables" ON)
option(OMOKAGE_FUZZ "Build only the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)
option(OMOKAGE_WERROR "Treat warnings as errors (the test command's normal build)" OFF)

# -Wshadow: an inner name hiding an outer one (local, parameter, member) makes
# code read one thing and do another.
add_compile_options(-Wall -Wextra -Wshadow)
if(OMOKAGE_WERROR)
  add_compile_options(-Werror)
endif()
if(OMOKAGE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(OMOKAGE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "OMOKAGE_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for the fuzzer in every library; the harnesses add libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(yaml-cpp REQUIRED)
find_package(dlib REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale libswresample)
pkg_check_modules(ESPEAK REQUIRED IMPORTED_TARGET espeak-ng)
# PocketSphinx: phonemes heard in recordings given without timing (docs/method.md, "Lip sync
# from a recording").
# Debian's sphinxbase.pc names /usr/include/sphinxbase, which the multiarch package does not
# have: only the include folders that exist are kept.
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx sphinxbase)
set(pocketsphinx_includes "")
foreach(dir ${POCKETSPHINX_INCLUDE_DIRS})
  if(IS_DIRECTORY ${dir})
    list(APPEND pocketsphinx_includes ${dir})
  endif()
endforeach()
add_library(pocketsphinx_sphinxbase INTERFACE)
target_include_directories(pocketsphinx_sphinxbase SYSTEM INTERFACE ${pocketsphinx_includes})
target_link_libraries(pocketsphinx_sphinxbase INTERFACE ${POCKETSPHINX_LINK_LIBRARIES})

# Source layout = architecture. Each folder of src/ is one stage and one library;
# a stage may use only the stages listed before it here.
#   see src/CMakeLists.txt for the stages and their order
add_subdirectory(src)

if(OMOKAGE_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

enable_testing()
add_subdirectory(tests)

if(OMOKAGE_BENCHMARKS)
  add_subdirectory(tools)
endif()
