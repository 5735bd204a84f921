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

void CheckOutputFile(const std::string& path) {
  if (path == "-") return;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file");
    if (!S_ISREG(st.st_mode)) {
      if (::access(path.c_str(), W_OK) != 0) throw InputError(Errno(path + ": cannot write"));
      return;
    }
  } else if (errno != ENOENT && errno != ENOTDIR) {
    throw InputError(Errno(path + ": cannot check the output file"));
  }
  // A new or replaced regular file: its temporary goes into the same folder.
  const std::string parent = std::filesystem::path(path).parent_path().string();
  const std::string folder = parent.empty() ? "." : parent;
  struct stat dir {};
  if (::stat(folder.c_str(), &dir) != 0) {
    if (errno == ENOENT) throw InputError(path + ": its folder " + folder + " does not exist");
    if (errno == ENOTDIR) throw InputError(path + ": " + folder + " is under a file, not a directory");
    throw InputError(Errno(path + ": cannot check its folder " + folder));
  }
  if (!S_ISDIR(dir.st_mode)) throw InputError(path + ": " + folder + " is a file, not a directory");
  if (::access(folder.c_str(), W_OK | X_OK) != 0) throw InputError(Errno(path + ": cannot write into " + folder));
}

void CheckOutputDirectory(const std::string& dir) {
  // The nearest existing path at or above `dir` must be a writable directory; the rest is
  // created by the command.
  for (std::filesystem::path p = dir; !p.empty(); p = p.parent_path()) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) {
      if (errno == ENOENT || errno == ENOTDIR) continue;
      throw InputError(Errno(dir + ": cannot check the output directory"));
    }
    if (!S_ISDIR(st.st_mode)) {
      throw InputError(p.string() == dir ? dir + ": is a file, not a directory"
                                         : dir + ": " + p.string() + " is a file, not a directory");
    }
    if (::access(p.c_str(), W_OK | X_OK) != 0) throw InputError(Errno(dir + ": cannot write into " + p.string()));
    return;
  }
}

void CheckInputFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) throw InputError(path + ": no such file");
    throw InputError(Errno(path + ": cannot read"));
  }
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file");
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": not a regular file");
}

std::string CreateTemporaryBeside(const std::string& path) {
  const std::filesystem::path p(path);
  const std::string extension = p.extension().string();
  std::string tmp =
      (p.parent_path() / std::string(".").append(p.filename().string()).append(".XXXXXX").append(extension)).string();
  const int fd = ::mkstemps(tmp.data(), static_cast<int>(extension.size()));
  if (fd < 0) throw InputError(Errno(path + ": cannot create a temporary file beside it"));
  const bool ok = ::fchmod(fd, 0644) == 0;
  ::close(fd);
  if (!ok) {
    const std::string m = Errno(tmp + ": cannot set its mode");
    ::unlink(tmp.c_str());
    throw InputError(m);
  }
  return tmp;
}

void CommitTemporary(const std::string& tmp, const std::string& path) {
  const int fd = ::open(tmp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string m = Errno(tmp + ": fsync failed");
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    throw InputError(m);
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string m = Errno(path + ": rename failed");
    ::unlink(tmp.c_str());
    throw InputError(m);
  }
  FsyncDirectory(std::filesystem::path(path).parent_path().string());
}

void WriteFileAtomic(const std::string& path, const std::string& text) {
  if (path == "-") return WriteAll(STDOUT_FILENO, text, "standard output");
  CheckOutputFile(path);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) return WriteDirectly(path, text);
  const std::string tmp = CreateTemporaryBeside(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) {
    const std::string m = Errno(tmp + ": cannot open for writing");
    ::unlink(tmp.c_str());
    throw InputError(m);
  }
  try {
    WriteAll(fd, text, tmp);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  CommitTemporary(tmp, path);
}

std::string ReadTextFile(const std::string& path, std::size_t max_bytes) {
  CheckInputFile(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::error_code ec;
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
