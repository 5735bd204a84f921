#include "faultline/common/files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "faultline/common/input_error.h"

namespace faultline::common {
namespace {

std::string Errno(const std::string& what) { return what + ": " + std::strerror(errno); }

// Writes to something that is not a regular file (a device, a FIFO): directly, no rename.
void WriteDirectly(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(Errno(path + ": cannot open for writing"));
  try {
    WriteAll(fd, text, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
}

}  // namespace

void WriteAll(int fd, const std::string& text, const std::string& path) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(Errno(path + ": write failed"));
    done += static_cast<std::size_t>(n);
  }
}

void FsyncDirectory(const std::string& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void WriteFileAtomic(const std::string& path, const std::string& text) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file");
    if (!S_ISREG(st.st_mode)) return WriteDirectly(path, text);
  }
  const std::filesystem::path p(path);
  const std::string dir = p.parent_path().string();
  std::string tmp = (p.parent_path() / std::string(".").append(p.filename().string()).append(".XXXXXX")).string();
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw InputError(Errno(path + ": cannot create a temporary file beside it"));
  try {
    WriteAll(fd, text, tmp);
    if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) throw InputError(Errno(tmp + ": fsync failed"));
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string m = Errno(path + ": rename failed");
    ::unlink(tmp.c_str());
    throw InputError(m);
  }
  FsyncDirectory(dir);
}

std::string ReadTextFile(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(path + ": no such file");
  if (!std::filesystem::is_regular_file(status)) throw InputError(path + ": not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot read its size");
  if (size > max_bytes) {
    throw InputError(path + ": file is " + std::to_string(size) + " bytes, more than the limit of " +
                     std::to_string(max_bytes));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace faultline::common
