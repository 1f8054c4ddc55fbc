// SPDX-License-Identifier: BSD-3-Clause
// The filters' threads: with VTK's default Sequential backend and no choice made, the core's loops
// run on STDThread with the hardware's threads; an explicit backend is kept.
#include "rvPlatform.h"
#include "rvTestUtilities.h"

#include "vtkRidgeValleyExecution.h"
#include "vtkRidgeValleyThreadPool.h"

#include "vtkSMPTools.h"

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>
#if !defined(_WIN32)
#include <sys/wait.h>
#include <unistd.h>
#endif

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

// The persistent pool (vtkRidgeValleyThreadPool.h): every job once, on the requested threads; nested
// and concurrent calls refused (their callers take vtkSMPTools' path); exceptions rethrown; a forked
// child gets its own threads.
TEST(ThreadPoolTest, EveryJobRunsOnceOnTheRequestedThreads)
{
  for (const int threads : { 2, 3 })
  {
    std::vector<std::atomic<int>> hits(10007);
    std::mutex m;
    std::set<std::thread::id> ids;
    ASSERT_TRUE(vtkRidgeValleyThreadPool::For(3, hits.size(), 97, threads,
      [&](std::size_t b, std::size_t e)
      {
        EXPECT_EQ((b - 3) % 97, 0u);
        EXPECT_EQ(e, std::min(hits.size(), b + 97));
        for (std::size_t i = b; i < e; ++i)
          ++hits[i];
        std::this_thread::sleep_for(std::chrono::microseconds(200));
        std::lock_guard<std::mutex> lock(m);
        ids.insert(std::this_thread::get_id());
      }));
    for (std::size_t i = 0; i < hits.size(); ++i)
      ASSERT_EQ(hits[i].load(), i < 3 ? 0 : 1) << i;
    EXPECT_EQ(static_cast<int>(ids.size()), threads);
  }
  // One job runs on the caller; fewer than two threads are refused.
  std::thread::id who;
  EXPECT_TRUE(vtkRidgeValleyThreadPool::For(0, 5, 8, 2,
    [&](std::size_t, std::size_t) { who = std::this_thread::get_id(); }));
  EXPECT_EQ(who, std::this_thread::get_id());
  EXPECT_FALSE(vtkRidgeValleyThreadPool::For(0, 5, 1, 1, [](std::size_t, std::size_t) {}));
}

TEST(ThreadPoolTest, NestedAndConcurrentCallsAreRefusedAndErrorsRethrown)
{
  std::atomic<int> nestedAccepted{ 0 }, jobs{ 0 };
  ASSERT_TRUE(vtkRidgeValleyThreadPool::For(0, 8, 1, 2,
    [&](std::size_t, std::size_t)
    {
      ++jobs;
      nestedAccepted += vtkRidgeValleyThreadPool::For(0, 4, 1, 2, [](std::size_t, std::size_t) {});
    }));
  EXPECT_EQ(jobs.load(), 8);
  EXPECT_EQ(nestedAccepted.load(), 0);
  // While one caller's loop runs, another caller (another thread) is refused, then accepted.
  std::atomic<bool> started{ false }, release{ false };
  std::thread first([&]()
    {
      vtkRidgeValleyThreadPool::For(0, 2, 1, 2,
        [&](std::size_t, std::size_t)
        {
          started = true;
          while (!release)
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        });
    });
  while (!started)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_FALSE(vtkRidgeValleyThreadPool::For(0, 4, 1, 2, [](std::size_t, std::size_t) {}));
  release = true;
  first.join();
  EXPECT_TRUE(vtkRidgeValleyThreadPool::For(0, 4, 1, 2, [](std::size_t, std::size_t) {}));
  // A job's exception reaches the caller after the loop, and the pool still works.
  std::atomic<int> ran{ 0 };
  EXPECT_THROW(vtkRidgeValleyThreadPool::For(0, 16, 1, 2,
                 [&](std::size_t b, std::size_t)
                 {
                   ++ran;
                   if (b == 5)
                     throw std::runtime_error("job 5");
                 }),
    std::runtime_error);
  EXPECT_EQ(ran.load(), 16);
  EXPECT_TRUE(vtkRidgeValleyThreadPool::For(0, 4, 1, 2, [](std::size_t, std::size_t) {}));
}

#if !defined(_WIN32)
TEST(ThreadPoolTest, AForkedChildStartsItsOwnThreads)
{
  ASSERT_TRUE(vtkRidgeValleyThreadPool::For(0, 4, 1, 2, [](std::size_t, std::size_t) {}));
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    std::atomic<int> jobs{ 0 };
    const bool ok = vtkRidgeValleyThreadPool::For(0, 64, 1, 2, [&](std::size_t, std::size_t) { ++jobs; });
    _exit(ok && jobs == 64 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
}
#endif

// RIDGEVALLEY_PORTABLE (rvPlatform.h) decides whether the hand-written wide kernels may run: CI runs
// the suite once with it set, so that the portable kernels are tested on a CPU that has the wide ones.
TEST(PlatformTest, PortableEnvironmentVariableTurnsTheWideKernelsOff)
{
  const char* value = std::getenv("RIDGEVALLEY_PORTABLE");
  const bool portable = value && value[0] != '\0' && std::string(value) != "0";
  EXPECT_EQ(rv::WideKernelsEnabled(), !portable);
}
