# tools: the `faultline` program. Commands register themselves in main.cc;
# simulator commands are compiled only with FAULTLINE_BUILD_SIM.
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

# faultline_tools: the commands as a library, so tests can call them in-process.
add_library(faultline_tools STATIC
  src/cli.cc
  src/hmm_command.cc
  src/isolate_command.cc
  src/trace_json.cc
  src/json_reader.cc)
target_include_directories(faultline_tools PUBLIC src)
target_link_libraries(faultline_tools
  PUBLIC faultline::isolation faultline::isolation_yaml CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
faultline_warnings(faultline_tools)
target_compile_definitions(faultline_tools PUBLIC FAULTLINE_VERSION="${PROJECT_VERSION}")

if(FAULTLINE_BUILD_SIM)
  include(${CMAKE_CURRENT_SOURCE_DIR}/sim_commands.cmake OPTIONAL)
endif()

add_executable(faultline src/main.cc)
target_link_libraries(faultline PRIVATE faultline_tools)
faultline_warnings(faultline)
install(TARGETS faultline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(FAULTLINE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(isolation_benchmark bench/isolation_benchmark.cc)
  target_link_libraries(isolation_benchmark PRIVATE faultline::isolation benchmark::benchmark)
  faultline_warnings(isolation_benchmark)
  include(${CMAKE_CURRENT_SOURCE_DIR}/bench/senses_benchmarks.cmake)
endif()
