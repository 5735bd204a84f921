# Scoring of campaigns (`faultline report DIR`), included by sim_commands.cmake.
# OpenCV draws the PNG figures; it stays private (report.h uses std, json and CLI11).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
target_sources(faultline_tools PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/report/report.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/report/scoring.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/report/plots.cc)
target_link_libraries(faultline_tools PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
