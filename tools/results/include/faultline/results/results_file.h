#pragma once
/// @file
/// The campaign's durable files. Results are JSON Lines, one episode record per
/// line, appended with one write() of the whole line followed by fsync, so a kill
/// at any instant leaves complete lines plus at most one truncated last line
/// (which ReadResults reports and Resume truncates away). Whole files
/// (campaign.json, merged outputs) are written with common::WriteFileAtomic.

#include <cstddef>
#include <string>
#include <vector>

#include "faultline/record/episode_record.h"

namespace faultline::results {

/// The most episodes a campaign may have (campaign files, `--episodes`, campaign.json).
inline constexpr int kMaxEpisodes = 10'000'000;

/// What campaign.json says about the results beside it (the campaign runner writes it;
/// resume and merge read it).
struct CampaignIdentity {
  std::string hash;  ///< of the resolved campaign and the build version
  std::string name;
  int episodes = 0;  ///< in [1, kMaxEpisodes]
  std::string text;  ///< the file as read
};

/// Reads `path` (a campaign.json). Throws InputError naming the file and the key when it is
/// missing, not JSON (duplicate keys included), or lacks a string `hash`, a string
/// `campaign.name` or an integer `campaign.episodes` in [1, kMaxEpisodes].
CampaignIdentity ReadCampaignIdentity(const std::string& path);

struct ResultsContents {
  std::vector<record::EpisodeRecord> records;  ///< the complete lines, in file order
  std::vector<std::string> lines;              ///< each record's line as written (no '\n')
  std::size_t complete_bytes = 0;       ///< length of the prefix of complete lines
  std::size_t file_bytes = 0;
  bool truncated_tail() const { return complete_bytes != file_bytes; }
};

/// Reads a JSON Lines results file (missing file: empty). A final line without
/// '\n' is not a record (truncated by a kill). Throws InputError naming path:line
/// when a complete line is not an episode record (record::FromJson).
ResultsContents ReadResults(const std::string& path);

/// Cuts `path` to `bytes` (drops a truncated last line) and fsyncs it.
void TruncateFile(const std::string& path, std::size_t bytes);

/// An append-only results file: each Append is one write() of the whole line and
/// an fsync; a write that fails part way (ENOSPC) is cut back to the line's start, so the
/// file keeps complete lines only. Creating the file fsyncs its directory too.
class AppendFile {
 public:
  explicit AppendFile(const std::string& path);
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;
  /// Takes an exclusive advisory lock (flock) on the file; false when another process
  /// holds it (another campaign appending to the same file).
  bool TryLock();
  /// `line` must end with '\n'. Throws InputError naming the file on I/O errors.
  void Append(const std::string& line);
  int fd() const { return fd_; }

 private:
  std::string path_;
  int fd_ = -1;
};

/// "0-3, 7, 9-12": sorted, distinct indices as compact ranges.
std::string FormatRanges(std::vector<int> indices);

}  // namespace faultline::results
