#include "faultline/common/data_paths.h"

#include <filesystem>
#include <system_error>

namespace faultline::common {

std::string BundledDataDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / FAULTLINE_INSTALL_DATADIR;
    if (exe.parent_path().filename() == "bin" && fs::is_directory(installed / "scenarios", ec)) {
      return installed.string();
    }
  }
  return FAULTLINE_SOURCE_DIR;
}

std::string DefaultParamsPath() { return BundledDataDir() + "/scenarios/params/default.yaml"; }

}  // namespace faultline::common
