# record: what leaves an episode: the typed episode record with its JSON (schema versions),
# the plan-trace format (typed events, one writer and one reader), the episode summary.
set(SUBSYS_DEPS faultline::common faultline::isolation nlohmann_json::nlohmann_json)
faultline_module(record
  SOURCES
    src/episode_record.cc
    src/trace_file.cc
    src/summary.cc
    src/isolation_lists.cc
    src/record_diff.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS fmt::fmt)
