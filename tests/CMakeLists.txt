# One GoogleTest executable per stage (tests/<stage>/*_test.cpp), discovered by CTest.
find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that read ../shared/ data say so in their name (*Shared*) and skip when absent.
set(OMOKAGE_SOURCE_DIR ${PROJECT_SOURCE_DIR})

function(omokage_stage_tests stage)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${stage}_tests ${sources})
  target_link_libraries(${stage}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${stage}_tests PRIVATE
    OMOKAGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OMOKAGE_BINARY="$<TARGET_FILE:omokage>")
  add_dependencies(${stage}_tests omokage)
  gtest_discover_tests(${stage}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# The stage graph is read from the sources themselves (src/CMakeLists.txt and each
# stage's includes and links).
omokage_stage_tests(layout)
omokage_stage_tests(util omokage_util)
omokage_stage_tests(geometry omokage_geometry)
omokage_stage_tests(texture omokage_texture)
omokage_stage_tests(actor omokage_actor)
omokage_stage_tests(engine omokage_engine)
omokage_stage_tests(synthetic omokage_synthetic)
omokage_stage_tests(timeline omokage_timeline)
omokage_stage_tests(speech omokage_speech)
omokage_stage_tests(video omokage_video)
omokage_stage_tests(render omokage_render)
# The PNG sequences and RGBA pictures are read back with OpenCV's own decoder.
find_package(OpenCV REQUIRED COMPONENTS imgcodecs)
target_link_libraries(render_tests PRIVATE opencv_imgcodecs)
target_link_libraries(engine_tests PRIVATE opencv_imgcodecs)
omokage_stage_tests(landmarks omokage_landmarks)
omokage_stage_tests(quality omokage_synthetic)
omokage_stage_tests(app omokage_app)

# Every C++ file laid out as .clang-format says.
add_test(NAME format_check COMMAND bash ${PROJECT_SOURCE_DIR}/tools/check-format.sh)
