// SPDX-License-Identifier: BSD-3-Clause
// The command line's output files (Applications/rvOutputFile): a write that runs out of memory is a
// failed write with the target untouched and no temporary left; VTK writers run without worker
// threads, where a std::bad_alloc would end the process.
#include "rvTestUtilities.h"

#include "rvOutputFile.h"

#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkXMLPolyDataWriter.h"

#include <dirent.h>

#include <fstream>
#include <iterator>
#include <new>
#include <stdexcept>
#include <string>

using OutputFileTest = rvtest::Test;

namespace
{
const std::string Out = RIDGEVALLEY_TEST_OUTPUT_DIR;

std::string ReadFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Files in `dir` whose name contains `part`.
int CountFiles(const std::string& dir, const std::string& part)
{
  int n = 0;
  if (DIR* d = ::opendir(dir.c_str()))
  {
    while (const dirent* e = ::readdir(d))
      n += std::string(e->d_name).find(part) != std::string::npos;
    ::closedir(d);
  }
  return n;
}

std::string FreshDirectory(const std::string& name)
{
  const std::string dir = Out + "/" + name;
  EXPECT_EQ(std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str()), 0);
  return dir;
}
} // namespace

TEST_F(OutputFileTest, AWriterOutOfMemoryIsAFailedWrite)
{
  const std::string dir = FreshDirectory("output-file-oom");
  const std::string target = dir + "/lines.vtp";
  std::ofstream(target) << "earlier";
  std::string error;
  bool temporaryExisted = false;
  const bool ok = rvapp::WriteAtomically(target,
    [&](const std::string& temporary, std::string&) -> bool
    {
      std::ofstream(temporary) << "half";
      temporaryExisted = CountFiles(dir, ".lines.vtp.partial-") == 1;
      throw std::bad_alloc();
    },
    error);
  EXPECT_FALSE(ok);
  EXPECT_TRUE(temporaryExisted);
  EXPECT_EQ(error, "cannot write " + target + ": out of memory");
  EXPECT_EQ(ReadFile(target), "earlier");
  EXPECT_EQ(CountFiles(dir, ".partial-"), 0);

  // Any other exception is the caller's, with the temporary removed as well.
  EXPECT_THROW(rvapp::WriteAtomically(target,
                 [&](const std::string& temporary, std::string&) -> bool
                 {
                   std::ofstream(temporary) << "half";
                   throw std::runtime_error("writer bug");
                 },
                 error),
    std::runtime_error);
  EXPECT_EQ(ReadFile(target), "earlier");
  EXPECT_EQ(CountFiles(dir, ".partial-"), 0);

  // A write that succeeds replaces the file.
  EXPECT_TRUE(rvapp::WriteAtomically(target,
    [](const std::string& temporary, std::string&)
    {
      std::ofstream(temporary) << "new";
      return true;
    },
    error))
    << error;
  EXPECT_EQ(ReadFile(target), "new");
}

TEST_F(OutputFileTest, WritersRunWithoutWorkerThreads)
{
  vtkSMPTools::LocalScope(vtkSMPTools::Config{ 2, "STDThread", false },
    [&]
    {
      const std::string dir = FreshDirectory("output-file-backend");
      vtkNew<vtkPolyData> empty;
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputData(empty);
      writer->SetFileName((dir + "/empty.vtp").c_str());
      std::string backend, reason;
      int threads = 0;
      EXPECT_TRUE(rvapp::RunWriter(writer,
        [&]
        {
          backend = vtkSMPTools::GetBackend();
          threads = vtkSMPTools::GetEstimatedNumberOfThreads();
          return writer->Write();
        },
        reason))
        << reason;
      EXPECT_EQ(backend, "Sequential");
      EXPECT_EQ(threads, 1);
      // The application's backend is back after the write.
      EXPECT_EQ(std::string(vtkSMPTools::GetBackend()), "STDThread");
      EXPECT_EQ(vtkSMPTools::GetEstimatedNumberOfThreads(), 2);
    });
}
