# results: a campaign's files on disk: the append-only, fsync'd results file (read, resume,
# truncate), merging shards with every episode exactly once, and the hand-over to scoring.
# Needs no simulator, so `faultline merge` works in the isolation-only build.
set(SUBSYS_DEPS faultline::record)
faultline_module(results
  SOURCES
    src/results_file.cc
    src/merge.cc
    src/campaign_report.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS faultline::common faultline::scoring fmt::fmt)
