# The campaign engine (tools/src/campaign): episode derivation and campaign files
# in-process; the process pool, watchdog, resume and merge through the real
# `faultline` program (with the real EpisodeRunner).
if(TARGET faultline_tools)
  faultline_test(campaign_spec_test SOURCES campaign_spec_test.cc LIBS faultline_tools)
  faultline_test(campaign_process_test SOURCES campaign_process_test.cc LIBS faultline_tools)
  add_dependencies(campaign_process_test faultline)
endif()
