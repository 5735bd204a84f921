# cli: the faultline program. One small file per command, each parsing its flags and
# calling a library function; the commands that need no simulator are always built.
add_library(faultline_cli STATIC
  app.cc
  hmm_command.cc
  isolate_command.cc
  report_command.cc
  calibrate_command.cc
  reisolate_command.cc
  merge_command.cc)
target_include_directories(faultline_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(faultline_cli
  PUBLIC CLI11::CLI11
  PRIVATE faultline::common faultline::record faultline::learned faultline::scoring faultline::results faultline::isolation
          faultline::isolation_yaml faultline::version nlohmann_json::nlohmann_json fmt::fmt)
faultline_warnings(faultline_cli)
if(FAULTLINE_BUILD_SIM)
  target_sources(faultline_cli PRIVATE run_command.cc render_command.cc campaign_command.cc replay_command.cc
                                     counterfactuals_command.cc)
  target_link_libraries(faultline_cli PRIVATE faultline::testbed faultline::campaign faultline::video)
  target_compile_definitions(faultline_cli PRIVATE FAULTLINE_WITH_SIM)
endif()

add_executable(faultline main.cc)
target_link_libraries(faultline PRIVATE faultline_cli)
faultline_warnings(faultline)
# Where the scripts, the tests and the README expect it: build/<preset>/tools/faultline.
set_target_properties(faultline PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
install(TARGETS faultline RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
