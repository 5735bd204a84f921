# campaign: campaign files (scenarios, randomisation, master seed) and the derivation of
# every episode from (master seed, index); the worker pool with its watchdog, appending
# records to the results file.
set(SUBSYS_DEPS faultline::testbed faultline::sim faultline::isolation faultline::record nlohmann_json::nlohmann_json)
faultline_module(campaign
  SOURCES
    src/campaign_spec.cc
    src/campaign_runner.cc
    src/replay.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS faultline::learned faultline::results faultline::common faultline::robots faultline::isolation_yaml
               faultline::version fmt::fmt)
