#include "faultline/results/results_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/common/json_reader.h"

namespace faultline::results {
namespace {

std::string Errno(const std::string& what) { return what + ": " + std::strerror(errno); }

constexpr std::size_t kMaxCampaignJsonBytes = std::size_t{64} << 20;

}  // namespace

CampaignIdentity ReadCampaignIdentity(const std::string& path) {
  CampaignIdentity id;
  id.text = common::ReadTextFile(path, kMaxCampaignJsonBytes);
  const common::JsonPlace place{path, 0};
  const nlohmann::json doc = common::ParseJson(id.text, place);
  common::JsonObject file(doc, place);
  id.hash = file.String("hash");
  common::JsonObject campaign = file.Object("campaign");
  id.name = campaign.String("name");
  id.episodes = campaign.Int("episodes");
  if (id.episodes < 1 || id.episodes > kMaxEpisodes) {
    campaign.Fail("episodes", std::to_string(id.episodes) + " is outside [1, " + std::to_string(kMaxEpisodes) + "]");
  }
  return id;
}

ResultsContents ReadResults(const std::string& path) {
  ResultsContents out;
  if (!std::filesystem::exists(path)) return out;
  common::CheckInputFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the results file");
  std::ostringstream s;
  s << in.rdbuf();
  const std::string text = s.str();
  out.file_bytes = text.size();
  std::size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // truncated tail
    ++line_no;
    const std::string line = text.substr(start, end - start);
    out.records.push_back(record::ParseRecordLine(line, path + ":" + std::to_string(line_no)));
    out.lines.push_back(line);
    start = end + 1;
    out.complete_bytes = start;
  }
  return out;
}

void TruncateFile(const std::string& path, std::size_t bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(Errno(path + ": cannot open to truncate"));
  if (::ftruncate(fd, static_cast<off_t>(bytes)) != 0 || ::fsync(fd) != 0) {
    const std::string m = Errno(path + ": cannot truncate");
    ::close(fd);
    throw InputError(m);
  }
  ::close(fd);
}

AppendFile::AppendFile(const std::string& path) : path_(path) {
  const bool existed = std::filesystem::exists(path);
  fd_ = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError(Errno(path + ": cannot open the results file for appending"));
  if (!existed) common::FsyncDirectory(std::filesystem::path(path).parent_path().string());
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool AppendFile::TryLock() { return ::flock(fd_, LOCK_EX | LOCK_NB) == 0; }

void AppendFile::Append(const std::string& line) {
  // Under the lock nobody else appends: the end now is where the line starts. A write that
  // fails part way (a full disk) is cut back off, so the file holds complete lines only.
  const off_t start = ::lseek(fd_, 0, SEEK_END);
  if (start < 0) throw InputError(Errno(path_ + ": cannot find the end of the results file"));
  try {
    common::WriteAll(fd_, line, path_);
  } catch (const InputError&) {
    if (::ftruncate(fd_, start) == 0) ::fsync(fd_);
    throw;
  }
  if (::fsync(fd_) != 0) throw InputError(Errno(path_ + ": fsync failed"));
}

std::string FormatRanges(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::string out;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += std::to_string(v[i]);
    if (j > i) out.append("-").append(std::to_string(v[j]));
    i = j + 1;
  }
  return out;
}

}  // namespace faultline::results
