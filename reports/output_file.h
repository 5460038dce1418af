#pragma once
/// @file
/// The files a command writes (--json, --junit, --report, --csv): checked before any work, so a
/// bad path fails the run before it prints a verdict, and written so that a reader never sees
/// half a file and a failed write is never a success.

#include <string>

namespace robocert::reports {

/// Throws InputError naming `option` unless `path` can be written: a regular file (existing
/// or not) in an existing, writable directory, or an existing writable non-regular file
/// (a device or FIFO such as /dev/stdout). Creates nothing.
void CheckOutputFile(const std::string& path, const std::string& option);

/// Throws InputError naming `option` unless `dir` is a writable directory or can be created
/// (its nearest existing ancestor is a writable directory). Creates nothing.
void CheckOutputDirectory(const std::string& dir, const std::string& option);

/// Writes `text` to `path`. A regular file is written to a temporary file in the same directory
/// and renamed over `path`, so a reader sees the old file or the whole new one; a non-regular
/// target (a device, a FIFO) is written in place, never renamed over. Every write and the close
/// are checked. @throws InputError naming `option`, the file and the system's reason (e.g. "No
/// space left on device"); no temporary file is left behind.
void WriteFileAtomically(const std::string& path, const std::string& text,
                         const std::string& option);

}  // namespace robocert::reports
