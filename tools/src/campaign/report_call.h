#pragma once
/// @file
/// The one place where the campaign engine hands records to the scoring module
/// (tools/src/report/report.h: WriteReport). Called at the end of a complete
/// unsharded campaign and by `faultline merge`.

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace faultline::tools::campaign {

/// Writes the campaign report into `dir` (report.h: WriteReport) and its headline
/// numbers on one line of `log`.
void WriteCampaignReport(const std::string& dir, const std::vector<nlohmann::json>& records, std::ostream& log);

}  // namespace faultline::tools::campaign
