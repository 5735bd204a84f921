# Campaign engine: `faultline campaign` (process pool, watchdog, resumable append-only
# results, --shard) and `faultline merge`; included by sim_commands.cmake. Needs the
# episode loop (episode_loop.cc) and the scoring module (report.cmake) of faultline_tools.
target_sources(faultline_tools PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/src/campaign/campaign_spec.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/campaign/campaign_runner.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/campaign/campaign_command.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/campaign/merge.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/campaign/report_call.cc
  ${CMAKE_CURRENT_LIST_DIR}/src/campaign/results_file.cc)
