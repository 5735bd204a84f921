# Perception on scenes rendered by the real OSMesa camera. The fixture (bundled objects,
# layouts, templates, frame conversion) is shared with the senses benchmarks.
add_library(faultline_senses_fixture STATIC senses_fixture.cc)
# senses.h (tools/src, header-only) is the tools layer's sim -> perception frame wiring.
target_include_directories(faultline_senses_fixture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  ${FAULTLINE_SOURCE_DIR}/tools/src)
target_link_libraries(faultline_senses_fixture PUBLIC faultline::sim faultline::perception)
faultline_warnings(faultline_senses_fixture)

# OpenCV reads the debugging PNGs back.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
faultline_test(perception_test
  SOURCES perception_test.cc layouts_test.cc params_test.cc
  LIBS faultline_senses_fixture opencv_core opencv_imgcodecs)
