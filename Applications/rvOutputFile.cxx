// SPDX-License-Identifier: BSD-3-Clause
#include "rvOutputFile.h"

#include "vtkRidgeValleyMessages.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkErrorCode.h"
#include "vtkNew.h"
#include "vtkSMPTools.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <new>

namespace rvapp
{
namespace
{
/// The temporary file being written, for the signal handler (async-signal-safe: a fixed buffer).
char PendingTemporary[4096] = { 0 };

extern "C" void RemovePendingAndExit(int sig)
{
  if (PendingTemporary[0])
    ::unlink(PendingTemporary);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void InstallHandlers()
{
  static bool installed = false;
  if (installed)
    return;
  installed = true;
  for (int sig : { SIGINT, SIGTERM, SIGHUP })
    std::signal(sig, RemovePendingAndExit);
  std::signal(SIGXFSZ, SIG_IGN);
}

std::string Directory(const std::string& path)
{
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos)
    return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

/// Calls `write` on `target`; running out of memory in it is a failed write ("out of memory").
bool CallWriter(const std::function<bool(const std::string&, std::string&)>& write,
  const std::string& target, std::string& reason)
{
  try
  {
    return write(target, reason);
  }
  catch (const std::bad_alloc&)
  {
    reason = "out of memory";
    return false;
  }
}
} // namespace

std::string WriteFailure(int err)
{
  if (err == EFBIG)
    return "the file-size limit was reached";
  if (err == ENOSPC)
    return "no space left on the device";
  return err != 0 ? std::strerror(err) : std::string();
}

std::string CheckWritable(const std::string& path)
{
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    return "it is a directory";
  const std::string dir = Directory(path);
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    return "no such directory '" + dir + "'";
  if (::access(dir.c_str(), W_OK) != 0)
    return "the directory '" + dir + "' is not writable";
  return std::string();
}

bool SameFile(const std::string& a, const std::string& b)
{
  struct stat sa, sb;
  return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
    sa.st_ino == sb.st_ino;
}

bool WriteAtomically(const std::string& path,
  const std::function<bool(const std::string& temporary, std::string& reason)>& write,
  std::string& error)
{
  InstallHandlers();
  std::string reason = CheckWritable(path);
  if (!reason.empty())
  {
    error = "cannot write " + path + ": " + reason;
    return false;
  }
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
  {
    // A device or a FIFO (/dev/stdout, a pipe): written in place, as it cannot be replaced.
    if (!CallWriter(write, path, reason))
    {
      error = "cannot write " + path + ": " + (reason.empty() ? "the writer failed" : reason);
      return false;
    }
    return true;
  }
  const std::string dir = Directory(path);
  const std::size_t slash = path.rfind('/');
  // The temporary keeps the target's extension (vtkPLYWriter appends ".ply" to a name without it).
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = base.rfind('.');
  const std::string extension = dot == std::string::npos || dot == 0 ? "" : base.substr(dot);
  std::string pattern = dir + "/." + base + ".partial-XXXXXX" + extension;
  if (pattern.size() >= sizeof(PendingTemporary))
  {
    error = "cannot write " + path + ": the path is too long";
    return false;
  }
  std::strcpy(PendingTemporary, pattern.c_str());
  const int fd = ::mkstemps(PendingTemporary, static_cast<int>(extension.size()));
  if (fd < 0)
  {
    PendingTemporary[0] = 0;
    error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  const std::string temporary = PendingTemporary;
  bool ok = false;
  try
  {
    ok = CallWriter(write, temporary, reason);
  }
  catch (...)
  {
    ::unlink(temporary.c_str());
    PendingTemporary[0] = 0;
    throw;
  }
  if (ok && std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    reason = std::strerror(errno);
    ok = false;
  }
  if (!ok)
  {
    ::unlink(temporary.c_str());
    error = "cannot write " + path + ": " + (reason.empty() ? "the writer failed" : reason);
  }
  PendingTemporary[0] = 0;
  return ok;
}

bool RunWriter(vtkAlgorithm* writer, const std::function<int()>& write, std::string& reason)
{
  std::string first;
  vtkNew<vtkCallbackCommand> capture;
  capture->SetClientData(&first);
  capture->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* call)
    {
      auto* message = static_cast<std::string*>(client);
      if (message->empty() && call)
        *message = vtkRidgeValleyMessages::Text(static_cast<const char*>(call));
    });
  const unsigned long errorTag = writer->AddObserver(vtkCommand::ErrorEvent, capture);
  const unsigned long warningTag = writer->AddObserver(vtkCommand::WarningEvent, capture);
  errno = 0;
  // Sequential: VTK's writers compute array ranges with vtkSMPTools, and a std::bad_alloc on one
  // of its worker threads would end the process (std::terminate) instead of failing the write.
  int status = 0;
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 1, "Sequential", false }, [&] { status = write(); });
  const int writeErrno = errno;
  const int code = static_cast<int>(writer->GetErrorCode());
  writer->RemoveObserver(errorTag);
  writer->RemoveObserver(warningTag);
  if (status == 1 && code == vtkErrorCode::NoError && first.empty())
    return true;
  if (writeErrno == EFBIG || writeErrno == ENOSPC)
    reason = WriteFailure(writeErrno);
  else if (code == vtkErrorCode::OutOfDiskSpaceError)
    reason = WriteFailure(ENOSPC);
  else if (code != vtkErrorCode::NoError)
    reason = vtkErrorCode::GetStringFromErrorCode(code);
  else if (!first.empty())
    reason = first;
  else
    reason = "the writer failed";
  return false;
}
} // namespace rvapp
