# Google Benchmark programs; each links the library it measures.
add_executable(isolation_benchmark isolation_benchmark.cc)
target_link_libraries(isolation_benchmark PRIVATE faultline::isolation benchmark::benchmark)
faultline_warnings(isolation_benchmark)

if(FAULTLINE_BUILD_SIM)
  add_executable(physics_benchmark physics_benchmark.cc)
  target_link_libraries(physics_benchmark PRIVATE faultline::testbed faultline::robots faultline::common
    benchmark::benchmark)
  faultline_warnings(physics_benchmark)

  # The senses: OSMesa RGB-D rendering, depth noise and the perception tick on the
  # testbed's reference scenes.
  add_executable(senses_benchmark render_benchmark.cc perception_benchmark.cc)
  target_link_libraries(senses_benchmark PRIVATE faultline::testbed benchmark::benchmark_main)
  faultline_warnings(senses_benchmark)
endif()
