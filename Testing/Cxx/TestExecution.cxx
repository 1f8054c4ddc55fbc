// SPDX-License-Identifier: BSD-3-Clause
// The filters' threads: with VTK's default Sequential backend and no choice made, the core's loops
// run on STDThread with the hardware's threads; an explicit backend is kept.
#include "rvPlatform.h"
#include "rvTestUtilities.h"

#include "vtkRidgeValleyExecution.h"

#include "vtkSMPTools.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <set>
#include <string>
#include <thread>

using ExecutionTest = rvtest::Test;

namespace
{
/// The number of distinct threads that ran a loop of 64 jobs of ~2 ms each through the context.
int ThreadsOfALoop()
{
  rv::ExecutionContext ctx = vtkRidgeValleyExecution::Make(nullptr);
  std::mutex m;
  std::set<std::thread::id> ids;
  ctx.For(0, 64, 1,
    [&](std::size_t b, std::size_t e)
    {
      for (std::size_t i = b; i < e; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      std::lock_guard<std::mutex> lock(m);
      ids.insert(std::this_thread::get_id());
    });
  return static_cast<int>(ids.size());
}
} // namespace

TEST_F(ExecutionTest, TheDefaultBackendUsesEveryCore)
{
  ASSERT_EQ(std::getenv("VTK_SMP_BACKEND_IN_USE"), nullptr) << "the test needs no explicit choice";
  const std::string before = vtkSMPTools::GetBackend();
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  vtkSMPTools::SetBackend("Sequential");
  EXPECT_TRUE(vtkRidgeValleyExecution::ChoosesBackend());
  if (cores > 1)
    EXPECT_GT(ThreadsOfALoop(), 1);
  else
    EXPECT_EQ(ThreadsOfALoop(), 1);
  // The loop's scope is left as it was found.
  EXPECT_EQ(std::string(vtkSMPTools::GetBackend()), "Sequential");
  // An explicit other backend is kept (STDThread limited to one thread: one thread runs the loop).
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(1);
  EXPECT_FALSE(vtkRidgeValleyExecution::ChoosesBackend());
  EXPECT_EQ(ThreadsOfALoop(), 1);
  vtkSMPTools::SetBackend(before.c_str());
  vtkSMPTools::Initialize(cores);
}

// RIDGEVALLEY_PORTABLE (rvPlatform.h) decides whether the hand-written wide kernels may run: CI runs
// the suite once with it set, so that the portable kernels are tested on a CPU that has the wide ones.
TEST(PlatformTest, PortableEnvironmentVariableTurnsTheWideKernelsOff)
{
  const char* value = std::getenv("RIDGEVALLEY_PORTABLE");
  const bool portable = value && value[0] != '\0' && std::string(value) != "0";
  EXPECT_EQ(rv::WideKernelsEnabled(), !portable);
}
