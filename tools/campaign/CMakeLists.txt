# campaign_spec: campaign files (scenarios, randomisation, master seed) and the derivation
# of every episode from (master seed, index). No simulator: it reads scenarios through
# faultline::scenario, so it is built for its fuzz target without the simulator too.
faultline_module(campaign_spec
  SOURCES
    src/campaign_spec.cc
  PUBLIC_DEPS faultline::scenario faultline::sim_base faultline::isolation nlohmann_json::nlohmann_json
  PRIVATE_DEPS faultline::learned faultline::common faultline::isolation_yaml)
# From results it uses only the header constant results::kMaxEpisodes: its include
# directory, not the library, so that the fuzz preset does not build scoring and results
# (about 90 s of its clean build on two cores) for one constant.
target_include_directories(faultline_campaign_spec PRIVATE
  $<TARGET_PROPERTY:faultline_results,INTERFACE_INCLUDE_DIRECTORIES>)

if(FAULTLINE_BUILD_SIM)
  # campaign: the worker pool with its watchdog, appending records to the results file, and
  # replay of one episode.
  set(SUBSYS_DEPS faultline::campaign_spec faultline::testbed faultline::sim faultline::isolation faultline::record
      nlohmann_json::nlohmann_json)
  faultline_module(campaign
    SOURCES
      src/campaign_runner.cc
      src/replay.cc
    PUBLIC_DEPS ${SUBSYS_DEPS}
    PRIVATE_DEPS faultline::learned faultline::results faultline::common faultline::robots faultline::isolation_yaml
                 faultline::version fmt::fmt)
endif()
