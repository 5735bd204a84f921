# tools: the testbed above the modules, one library per job, and the faultline program.
#   common   InputError, durable files, strict JSON reading, bundled data paths
#   record   the typed episode record, the trace format, the episode summary
#   learned  the learned baseline isolator (a random forest over the records' symbols)
#   scoring  metrics, confusion matrices, report and figures, calibration from records
#   results  results files, resume, merge                       (the five above: no simulator)
#   testbed  scenario files (`scenario`: no simulator), sensor bridge, monitor, episode
#            loop (simulator)
#   campaign campaign files and episode derivation (`campaign_spec`: no simulator), worker
#            pool, replay (simulator)
#   video    the episode video: an EpisodeObserver writing MP4  (simulator)
#   cli      main and one file per command
add_subdirectory(common)
add_subdirectory(record)
add_subdirectory(learned)
add_subdirectory(scoring)
add_subdirectory(results)
if(FAULTLINE_BUILD_READERS)
  add_subdirectory(testbed)
  add_subdirectory(campaign)
endif()
if(FAULTLINE_BUILD_SIM)
  add_subdirectory(video)
endif()
add_subdirectory(cli)
if(FAULTLINE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
