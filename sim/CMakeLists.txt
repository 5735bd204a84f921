# sim: being written (physics helper owns this file).
# The OSMesa camera's sources and dependencies are declared by the senses work in
# render.cmake, which sets FAULTLINE_SIM_RENDER_SOURCES and FAULTLINE_SIM_RENDER_DEPS.
include(${CMAKE_CURRENT_SOURCE_DIR}/render.cmake OPTIONAL)
