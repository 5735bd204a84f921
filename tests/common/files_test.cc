// Durable output (faultline/common/files.h): what WriteFileAtomic does with each kind of
// path, and the checks that refuse an unusable output path before any work.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "test_paths.h"

namespace faultline::common {
namespace {

namespace fs = std::filesystem;
using faultline::testing::MakeTempDir;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::size_t Entries(const std::string& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// A private null device, not /dev/null itself: a regression here must not break the machine.
TEST(WriteFileAtomic, CharacterDeviceIsWrittenNotReplaced) {
  const std::string dir = MakeTempDir("files-dev");
  const std::string device = dir + "/null";
  if (::mknod(device.c_str(), S_IFCHR | 0666, ::makedev(1, 3)) != 0) GTEST_SKIP() << "mknod not permitted";
  WriteFileAtomic(device, "record\n");
  struct stat st {};
  ASSERT_EQ(::stat(device.c_str(), &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "the device was replaced by a file";
  EXPECT_EQ(Entries(dir), 1u) << "a temporary file was left beside the device";
  fs::remove_all(dir);
}

TEST(WriteFileAtomic, FifoIsWrittenDirectly) {
  const std::string dir = MakeTempDir("files-fifo");
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  WriteFileAtomic(fifo, "record\n");
  char buffer[16] = {};
  EXPECT_EQ(::read(reader, buffer, sizeof buffer), 7);
  EXPECT_STREQ(buffer, "record\n");
  ::close(reader);
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(Entries(dir), 1u);
  fs::remove_all(dir);
}

TEST(WriteFileAtomic, DashIsTheStandardOutput) {
  ::testing::internal::CaptureStdout();
  WriteFileAtomic("-", "record\n");
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "record\n");
  EXPECT_FALSE(fs::exists("-"));
}

TEST(WriteFileAtomic, RegularFileIsReplacedWithoutATemporaryLeft) {
  const std::string dir = MakeTempDir("files-reg");
  const std::string path = dir + "/out.json";
  std::ofstream(path) << "old\n";
  WriteFileAtomic(path, "new\n");
  EXPECT_EQ(ReadTextFile(path, 100), "new\n");
  EXPECT_EQ(Entries(dir), 1u);
  fs::remove_all(dir);
}

// In a child process: writes 1 MiB to `path` under a 16 KiB file size limit and exits 3
// after printing the InputError, 0 if the write claims success.
[[noreturn]] void WriteBeyondTheFileSizeLimit(const std::string& path) {
  struct rlimit limit {};
  limit.rlim_cur = limit.rlim_max = 16384;
  ::setrlimit(RLIMIT_FSIZE, &limit);
  std::signal(SIGXFSZ, SIG_IGN);  // a failed write, not a killed process
  try {
    WriteFileAtomic(path, std::string(std::size_t{1} << 20, 'x'));
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(3);
  }
  std::exit(0);
}

// A disk that fills up part way through a write (here the file size limit, which fails a
// write with EFBIG as a full disk fails it with ENOSPC, after a first partial write): the
// error names the file, the old contents stay whole and no temporary is left.
TEST(WriteFileAtomic, AWriteThatRunsOutOfSpaceLeavesTheOldFileWhole) {
  const std::string dir = MakeTempDir("files-full");
  const std::string path = dir + "/out.json";
  std::ofstream(path) << "old\n";
  EXPECT_EXIT(WriteBeyondTheFileSizeLimit(path), ::testing::ExitedWithCode(3),
              "out\\.json.*: write failed: File too large");
  EXPECT_EQ(ReadTextFile(path, 100), "old\n");
  EXPECT_EQ(Entries(dir), 1u);
  fs::remove_all(dir);
}

// The video's path to durability: a temporary with the output's extension beside it,
// invisible under the output's name until committed.
TEST(CommitTemporary, TheOutputAppearsOnlyWhenCommitted) {
  const std::string dir = MakeTempDir("files-tmp");
  const std::string path = dir + "/episode.mp4";
  const std::string tmp = CreateTemporaryBeside(path);
  EXPECT_EQ(fs::path(tmp).parent_path(), fs::path(dir));
  EXPECT_EQ(fs::path(tmp).extension(), ".mp4");
  std::ofstream(tmp) << "frames";
  EXPECT_FALSE(fs::exists(path));
  CommitTemporary(tmp, path);
  EXPECT_EQ(ReadTextFile(path, 100), "frames");
  EXPECT_EQ(Entries(dir), 1u);
  EXPECT_THAT([&] { CreateTemporaryBeside(dir + "/missing/episode.mp4"); },
              ThrowsMessage<InputError>(HasSubstr("missing/episode.mp4: cannot create a temporary")));
  fs::remove_all(dir);
}

TEST(WriteFileAtomic, DirectoryIsRefusedAndNoTemporaryIsLeft) {
  const std::string dir = MakeTempDir("files-dir");
  const std::string target = dir + "/out";
  fs::create_directory(target);
  EXPECT_THAT([&] { WriteFileAtomic(target, "record\n"); },
              ThrowsMessage<InputError>(HasSubstr(target + ": is a directory, not a file")));
  EXPECT_EQ(Entries(dir), 1u);
  EXPECT_EQ(Entries(target), 0u);
  fs::remove_all(dir);
}

TEST(CheckOutputFile, AcceptsANewFileADeviceAndDash) {
  const std::string dir = MakeTempDir("files-ok");
  EXPECT_NO_THROW(CheckOutputFile(dir + "/new.json"));
  EXPECT_NO_THROW(CheckOutputFile("/dev/null"));
  EXPECT_NO_THROW(CheckOutputFile("-"));
  EXPECT_EQ(Entries(dir), 0u) << "checking writes nothing";
  fs::remove_all(dir);
}

TEST(CheckOutputFile, NamesWhatIsInTheWay) {
  const std::string dir = MakeTempDir("files-way");
  const std::string file = dir + "/file";
  std::ofstream(file) << "x";
  EXPECT_THAT([&] { CheckOutputFile(dir); }, ThrowsMessage<InputError>(HasSubstr(dir + ": is a directory, not a file")));
  EXPECT_THAT([&] { CheckOutputFile(file + "/t.jsonl"); },
              ThrowsMessage<InputError>(HasSubstr(file + "/t.jsonl: " + file + " is a file, not a directory")));
  EXPECT_THAT([&] { CheckOutputFile(file + "/a/t.jsonl"); },
              ThrowsMessage<InputError>(HasSubstr(file + "/a is under a file")));
  EXPECT_THAT([&] { CheckOutputFile(dir + "/none/t.jsonl"); },
              ThrowsMessage<InputError>(HasSubstr("its folder " + dir + "/none does not exist")));
  fs::remove_all(dir);
}

TEST(CheckOutputDirectory, AcceptsADirectoryToCreateAndCreatesNothing) {
  const std::string dir = MakeTempDir("files-mkdir");
  EXPECT_NO_THROW(CheckOutputDirectory(dir));
  EXPECT_NO_THROW(CheckOutputDirectory(dir + "/a/b/c"));
  EXPECT_EQ(Entries(dir), 0u);
  fs::remove_all(dir);
}

TEST(CheckOutputDirectory, NamesTheFileInTheWay) {
  const std::string dir = MakeTempDir("files-mkdir-way");
  const std::string file = dir + "/file";
  std::ofstream(file) << "x";
  EXPECT_THAT([&] { CheckOutputDirectory(file); },
              ThrowsMessage<InputError>(HasSubstr(file + ": is a file, not a directory")));
  EXPECT_THAT([&] { CheckOutputDirectory(file + "/frames/x"); },
              ThrowsMessage<InputError>(HasSubstr(file + "/frames/x: " + file + " is a file, not a directory")));
  fs::remove_all(dir);
}

TEST(ReadTextFile, NamesADirectoryAsADirectory) {
  const std::string dir = MakeTempDir("files-read");
  EXPECT_THAT([&] { ReadTextFile(dir, 1000); }, ThrowsMessage<InputError>(HasSubstr(dir + ": is a directory, not a file")));
  EXPECT_THAT([&] { ReadTextFile(dir + "/none", 1000); }, ThrowsMessage<InputError>(HasSubstr("no such file")));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace faultline::common
