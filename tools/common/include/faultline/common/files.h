#pragma once
/// @file
/// Durable file output, the one mechanism every faultline output goes through (DESIGN.md
/// section 10: a result written with rename but without fsync can be empty after a crash).

#include <cstddef>
#include <string>

namespace faultline::common {

/// Writes `text` to `path` durably. A regular file (or a path that does not exist yet) is
/// replaced atomically: temporary file beside it, write, fsync, rename over `path`, fsync
/// of the directory; readers see the old or the new contents, never a part. Anything else
/// that already exists at `path` (a device such as /dev/null, a FIFO) is written directly,
/// never renamed over, and `-` is the standard output. Throws InputError naming `path` when
/// it is a directory, its folder does not exist or is not writable, or a write fails.
void WriteFileAtomic(const std::string& path, const std::string& text);

/// For outputs a library writes by file name (a video): creates an empty temporary file
/// beside `path`, ".<name>.XXXXXX<extension of path>" (the extension kept for writers that
/// choose a format by it), and returns its name; finish with CommitTemporary, or unlink it
/// on failure. Throws InputError naming `path` when it cannot be created.
std::string CreateTemporaryBeside(const std::string& path);

/// Makes the finished temporary `tmp` (CreateTemporaryBeside) the file `path`, as
/// WriteFileAtomic does: fsync, rename over `path`, fsync of the directory. On failure
/// removes `tmp` and throws InputError naming the file.
void CommitTemporary(const std::string& tmp, const std::string& path);

/// Checks, before any work, that WriteFileAtomic can write `path`: `-`, an existing file
/// that is not a directory (a regular file, a device, a FIFO), or a new name in an existing,
/// writable directory. Throws InputError naming `path` and what is in the way otherwise.
void CheckOutputFile(const std::string& path);

/// Checks, before any work, that `dir` is a directory or can be created: nothing but
/// directories at `dir` and above it. Throws InputError naming `dir` and the file in the way.
void CheckOutputDirectory(const std::string& dir);

/// Throws InputError naming `path` unless it is an existing regular file ("no such file",
/// "is a directory, not a file", "not a regular file").
void CheckInputFile(const std::string& path);

/// Writes all of `text` to the open descriptor `fd` (retrying short writes and EINTR).
/// Throws InputError naming `path` on failure (ENOSPC included).
void WriteAll(int fd, const std::string& text, const std::string& path);

/// fsyncs the directory `dir` ("" = the working directory) so that a file created or
/// renamed in it survives a crash. Best effort: file systems that refuse directory
/// descriptors are ignored.
void FsyncDirectory(const std::string& dir);

/// Reads a whole regular file. Throws InputError naming `path` if it is not one
/// (CheckInputFile), is unreadable, or is larger than `max_bytes`.
std::string ReadTextFile(const std::string& path, std::size_t max_bytes);

}  // namespace faultline::common
