# video: the episode video (robot camera with perception's view, overview camera, belief
# timeline) as a testbed::EpisodeObserver writing MP4 through OpenCV's FFmpeg backend.
# The timeline drawing is scoring's (belief_timeline.h says how it is wired for now).
set(SUBSYS_DEPS faultline::testbed faultline::record)
faultline_module(video
  SOURCES
    src/episode_video.cc
    src/local_timeline.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS faultline::common faultline::sim faultline::isolation faultline::scoring fmt::fmt
               opencv_core opencv_imgproc opencv_videoio)
