# perception: RGB-D frame -> point cloud -> support planes, segments, template detections ->
# isolation::Observation. Never sees the simulator. PCL and OpenCV stay private: the public
# headers use std and Eigen only.
set(SUBSYS_DEPS faultline::isolation)
set(SUBSYS_PRIVATE_DEPS ${PCL_COMMON_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_IO_LIBRARIES}
  opencv_core opencv_imgproc opencv_imgcodecs)
faultline_module(perception
  SOURCES
    src/perception.cc
    src/pcd_io.cc
    src/frame_io.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS ${SUBSYS_PRIVATE_DEPS})
