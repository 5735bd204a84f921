# Perception on the testbed's reference scenes rendered by the real OSMesa camera
# (OpenCV reads the debugging PNGs back).
faultline_test(perception_test
  SOURCES perception_test.cc layouts_test.cc params_test.cc markers_test.cc
  LIBS faultline::testbed faultline::perception opencv_core opencv_imgcodecs)

# The grid clustering, a detail of perception (perception/src), against PCL's kd-tree
# clustering it replaced.
faultline_test(perception_clusters_test
  SOURCES chroma_clusters_test.cc
  LIBS ${PCL_COMMON_LIBRARIES} ${PCL_SEARCH_LIBRARIES} ${PCL_KDTREE_LIBRARIES} ${PCL_SEGMENTATION_LIBRARIES})
target_include_directories(perception_clusters_test PRIVATE ${FAULTLINE_SOURCE_DIR}/perception/src)
