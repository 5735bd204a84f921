# common: what every tools library shares: the InputError type, durable file output
# (atomic + fsync), the strict JSON reader, and where the bundled data lives.
set(SUBSYS_DEPS nlohmann_json::nlohmann_json)
faultline_module(common
  SOURCES
    src/files.cc
    src/json_reader.cc
    src/json_diff.cc
    src/data_paths.cc
  PUBLIC_DEPS ${SUBSYS_DEPS})
target_compile_definitions(faultline_common PRIVATE
  FAULTLINE_SOURCE_DIR="${FAULTLINE_SOURCE_DIR}"
  FAULTLINE_INSTALL_DATADIR="${FAULTLINE_INSTALL_DATADIR}")
