// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRidgeValleyThreadPool.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <iterator>
#include <mutex>
#include <thread>
#include <vector>

#if defined(_WIN32)
#include <process.h>
#define RV_PROCESS_ID _getpid
#else
#include <unistd.h>
#define RV_PROCESS_ID getpid
#endif

namespace vtkRidgeValleyThreadPool
{
namespace
{
thread_local bool InJob = false;

class Pool
{
public:
  explicit Pool(int workers)
    : Workers(static_cast<std::size_t>(workers))
  {
    for (int w = 0; w < workers; ++w)
    {
      std::thread([this]() { this->WorkerLoop(); }).detach();
    }
  }

  /// Runs one loop; the caller holds the user lock.
  void Run(std::size_t begin, std::size_t end, std::size_t grain, const RangeBody& body)
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Body = &body;
      this->Begin = begin;
      this->End = end;
      this->Grain = grain;
      this->Jobs = (end - begin + grain - 1) / grain;
      this->Next.store(0, std::memory_order_relaxed);
      this->Finished.store(0, std::memory_order_relaxed);
      this->Error = nullptr;
      this->Generation.fetch_add(1, std::memory_order_release);
    }
    this->Wake.notify_all();
    this->Work();
    std::unique_lock<std::mutex> lock(this->Mutex);
    this->Done.wait(
      lock, [this]() { return this->Finished.load(std::memory_order_acquire) == this->Workers; });
    this->Body = nullptr;
    if (this->Error)
    {
      std::exception_ptr error = this->Error;
      this->Error = nullptr;
      lock.unlock();
      std::rethrow_exception(error);
    }
  }

  std::mutex User; // one caller at a time

private:
  void Work()
  {
    InJob = true;
    for (;;)
    {
      const std::size_t j = this->Next.fetch_add(1, std::memory_order_relaxed);
      if (j >= this->Jobs)
      {
        break;
      }
      const std::size_t b = this->Begin + j * this->Grain;
      try
      {
        (*this->Body)(b, std::min(this->End, b + this->Grain));
      }
      catch (...)
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
        if (!this->Error)
        {
          this->Error = std::current_exception();
        }
      }
    }
    InJob = false;
  }

  void WorkerLoop()
  {
    std::size_t seen = 0;
    for (;;)
    {
      auto started = [&]() { return this->Generation.load(std::memory_order_acquire) != seen; };
      {
        std::unique_lock<std::mutex> lock(this->Mutex);
        this->Wake.wait(lock, started);
      }
      seen = this->Generation.load(std::memory_order_acquire);
      this->Work();
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
        this->Finished.fetch_add(1, std::memory_order_release);
      }
      this->Done.notify_one();
    }
  }

  const std::size_t Workers; // threads besides the caller's
  std::mutex Mutex;
  std::condition_variable Wake, Done;
  std::atomic<std::size_t> Generation{ 0 };
  std::atomic<std::size_t> Finished{ 0 };
  const RangeBody* Body = nullptr;
  std::size_t Begin = 0, End = 0, Grain = 1, Jobs = 0;
  std::atomic<std::size_t> Next{ 0 };
  std::exception_ptr Error;
};

std::mutex PoolMutex;          // guards Pools and PoolsProcess
std::vector<Pool*> Pools;      // by number of threads; never deleted (their threads wait until the end)
std::vector<Pool*> Forked;     // pools of the parent process, whose threads a forked child lacks
long PoolsProcess = 0;         // the process that started Pools
} // namespace

bool For(std::size_t begin, std::size_t end, std::size_t grain, int threads, const RangeBody& body)
{
  if (InJob || threads < 2 || begin >= end)
  {
    return false;
  }
  grain = std::max<std::size_t>(grain, 1);
  Pool* pool = nullptr;
  {
    std::lock_guard<std::mutex> lock(PoolMutex);
    const long pid = static_cast<long>(RV_PROCESS_ID());
    if (pid != PoolsProcess)
    {
      // After fork the parent's threads are gone: the child starts its own.
      std::copy_if(Pools.begin(), Pools.end(), std::back_inserter(Forked), [](Pool* p) { return p; });
      Pools.clear();
      PoolsProcess = pid;
    }
    const std::size_t count = static_cast<std::size_t>(threads);
    if (Pools.size() <= count)
    {
      Pools.resize(count + 1, nullptr);
    }
    if (!Pools[count])
    {
      Pools[count] = new Pool(threads - 1);
    }
    pool = Pools[count];
  }
  std::unique_lock<std::mutex> user(pool->User, std::try_to_lock);
  if (!user)
  {
    return false;
  }
  if ((end - begin + grain - 1) / grain < 2)
  {
    InJob = true;
    try
    {
      body(begin, end);
    }
    catch (...)
    {
      InJob = false;
      throw;
    }
    InJob = false;
    return true;
  }
  pool->Run(begin, end, grain, body);
  return true;
}
} // namespace vtkRidgeValleyThreadPool
