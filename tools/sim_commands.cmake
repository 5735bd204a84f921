# Simulator commands of the `faultline` program (included by tools/CMakeLists.txt
# when FAULTLINE_BUILD_SIM): `run` and the scenario loader.
target_sources(faultline_tools PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/sim_commands.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/run_command.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/episode_loop.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/monitor.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/calibrate_command.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/scenario_loader.cc)
# `render` (senses work): the camera's images, written through perception's PNG writers.
target_sources(faultline_tools PRIVATE ${CMAKE_CURRENT_LIST_DIR}/src/render_command.cc)
target_link_libraries(faultline_tools PUBLIC faultline::perception)
target_link_libraries(faultline_tools PUBLIC faultline::sim faultline::robots faultline::isolation_yaml)
target_compile_definitions(faultline_tools PUBLIC FAULTLINE_WITH_SIM)
target_compile_definitions(faultline_tools PRIVATE FAULTLINE_SOURCE_DIR="${FAULTLINE_SOURCE_DIR}")

if(FAULTLINE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(physics_benchmark ${CMAKE_CURRENT_LIST_DIR}/bench/physics_benchmark.cc)
  target_link_libraries(physics_benchmark PRIVATE faultline_tools benchmark::benchmark)
  target_compile_definitions(physics_benchmark PRIVATE FAULTLINE_SOURCE_DIR="${FAULTLINE_SOURCE_DIR}")
  faultline_warnings(physics_benchmark)
endif()

# Campaign engine (campaign, merge) and scoring (report) declare their sources here.
include(${CMAKE_CURRENT_LIST_DIR}/campaign.cmake OPTIONAL)
include(${CMAKE_CURRENT_LIST_DIR}/report.cmake OPTIONAL)
