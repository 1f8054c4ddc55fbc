// SPDX-License-Identifier: BSD-3-Clause
// Output files of the command line: written whole or not at all.
#ifndef rvOutputFile_h
#define rvOutputFile_h

#include <functional>
#include <string>

class vtkAlgorithm;

namespace rvapp
{
/**
 * Writes `path` through a temporary file in the same directory: `write` is given the temporary's
 * name and returns false with a reason on failure; only on success is the temporary renamed onto
 * `path` (with the permissions a new file would get), otherwise it is removed and `path` is left as
 * it was. On failure `error` reads "cannot write PATH: REASON"; a std::bad_alloc thrown by `write`
 * is such a failure, with REASON "out of memory" (any other exception is passed on, the temporary
 * removed). An existing target that is not a regular file (a device such as /dev/stdout, a FIFO)
 * is written in place.
 *
 * While a write is under way, SIGINT, SIGTERM and SIGHUP remove the temporary before the process
 * ends; SIGXFSZ is ignored, so that a file-size limit is a failed write instead of a killed process.
 */
bool WriteAtomically(const std::string& path,
  const std::function<bool(const std::string& temporary, std::string& reason)>& write,
  std::string& error);

/// Runs `write` (e.g. a VTK writer's Write()) on `writer`, whose file name is set; false with a
/// reason if it reports an error (its own messages are taken as the reason instead of being printed).
/// `write` runs on VTK's Sequential backend (no worker thread that an exception could end).
bool RunWriter(vtkAlgorithm* writer, const std::function<int()>& write, std::string& reason);

/// The reason a write failed with `err` (an errno value): the file-size limit, a full device,
/// strerror otherwise; empty for 0 (the caller knows better).
std::string WriteFailure(int err);

/// Why `path` cannot be written (its directory is missing, it is a directory), or empty.
std::string CheckWritable(const std::string& path);

/// True if both name the same existing file.
bool SameFile(const std::string& a, const std::string& b);
} // namespace rvapp

#endif
