# Benchmarks of the senses: OSMesa RGB-D rendering and the perception tick, one program.
# include()d from tools/CMakeLists.txt inside if(FAULTLINE_BUILD_BENCHMARKS), with the
# simulator on. The hand-built scenes come from the perception tests' fixture, compiled in
# here so the benchmarks do not depend on FAULTLINE_BUILD_TESTS.
if(FAULTLINE_BUILD_SIM)
  find_package(benchmark REQUIRED)
  add_executable(senses_benchmark
    ${CMAKE_CURRENT_LIST_DIR}/render_benchmark.cc
    ${CMAKE_CURRENT_LIST_DIR}/perception_benchmark.cc
    ${FAULTLINE_SOURCE_DIR}/tests/perception/senses_fixture.cc)
  target_include_directories(senses_benchmark PRIVATE ${FAULTLINE_SOURCE_DIR}/tests/perception
    ${FAULTLINE_SOURCE_DIR}/tools/src)
  target_link_libraries(senses_benchmark PRIVATE faultline::sim faultline::perception
    benchmark::benchmark_main)
  faultline_warnings(senses_benchmark)
endif()
