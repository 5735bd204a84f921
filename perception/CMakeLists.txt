# perception_params: PerceptionParams and its validation (std and Eigen only), which the
# scenario reader needs; built for the fuzz targets without the simulator too.
faultline_module(perception_params
  SOURCES
    src/perception_params.cc
  PUBLIC_DEPS faultline::isolation)

if(FAULTLINE_BUILD_SIM)
  # perception: RGB-D frame -> point cloud -> support planes, segments, template detections ->
  # isolation::Observation. Never sees the simulator. PCL and OpenCV stay private: the public
  # headers use std and Eigen only.
  set(SUBSYS_DEPS faultline::perception_params faultline::isolation)
  set(SUBSYS_PRIVATE_DEPS ${PCL_COMMON_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_IO_LIBRARIES}
    opencv_core opencv_imgproc opencv_imgcodecs)
  faultline_module(perception
    SOURCES
      src/perception.cc
      src/pcd_io.cc
      src/frame_io.cc
    PUBLIC_DEPS ${SUBSYS_DEPS}
    PRIVATE_DEPS ${SUBSYS_PRIVATE_DEPS})
endif()
