# video: the episode video (robot camera with perception's view, overview camera, belief
# timeline) as a testbed::EpisodeObserver writing MP4 through OpenCV's FFmpeg backend.
# The belief strip is scoring's timeline drawing (scoring/timeline.h), as in the report.
set(SUBSYS_DEPS faultline::testbed faultline::record)
faultline_module(video
  SOURCES
    src/episode_video.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS faultline::common faultline::sim faultline::isolation faultline::scoring fmt::fmt
               opencv_core opencv_imgproc opencv_videoio)
