// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRidgeValleyExecution.h
 * @brief (private) binds the numerical core's ExecutionContext to vtkSMPTools and a vtkAlgorithm.
 *
 * Threads come from vtkSMPTools: the backend the application chose applies, except VTK's default
 * Sequential when nobody chose it (VTK_SMP_BACKEND_IN_USE unset, the backend never changed from
 * Sequential): then the filters run on STDThread with the default number of threads (all hardware
 * threads, or VTK_SMP_MAX_THREADS), so that ParaView, pvpython and VTK Python use every core as the
 * command line does. An explicit choice is VTK_SMP_BACKEND_IN_USE (e.g. Sequential) or another
 * backend set with vtkSMPTools::SetBackend (a SetBackend("Sequential") cannot be told from the
 * default: use the environment variable). Progress is
 * mapped into [begin, end] of the algorithm's progress and reported from the calling thread; abort is
 * the algorithm's CheckAbort() (its AbortExecute flag or its container's), polled from that thread.
 * An exception thrown by a loop body on any thread is rethrown on the calling thread after the loop
 * (the first one; vtkRidgeValleyGuard turns it into the algorithm's error).
 */
#ifndef vtkRidgeValleyExecution_h
#define vtkRidgeValleyExecution_h

#include "rvExecution.h"
#include "vtkRidgeValleyThreadPool.h"

#include "vtkAlgorithm.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>

namespace vtkRidgeValleyExecution
{
/// True when the filters choose the backend (see the file's description).
inline bool ChoosesBackend()
{
  static const bool unset = std::getenv("VTK_SMP_BACKEND_IN_USE") == nullptr;
  return unset && std::strcmp(vtkSMPTools::GetBackend(), "Sequential") == 0;
}

/// Runs `body` with the backend the filters run on.
template <typename Body>
void WithBackend(Body&& body)
{
  if (ChoosesBackend())
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ 0, "STDThread", false }, body);
  }
  else
  {
    body();
  }
}

inline rv::ExecutionContext Make(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0)
{
  rv::ExecutionContext ctx;
  ctx.ParallelFor = [](std::size_t b, std::size_t e, std::size_t grain,
                      const rv::ExecutionContext::RangeBody& body)
  {
    // At most JobsPerThread jobs per thread: VTK 9.2's STDThread backend starts a pool per call
    // and queues one job per grain, and the core's grains (256-2,048 indices) are sized for work per
    // index, not for that dispatch. The CG's vector passes over 2e6 rows were ~1,000-2,000 jobs of
    // about a microsecond each, and two threads were 1.5 busy during the finest level's solve.
    WithBackend(
      [&]()
      {
        constexpr std::size_t JobsPerThread = 16;
        const std::size_t threads =
          static_cast<std::size_t>(std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads()));
        if (threads == 1)
        {
          body(b, e); // no thread to start (VTK 9.2's STDThread backend would start one)
          return;
        }
        const std::size_t jobs = JobsPerThread * threads;
        const std::size_t g = std::max(grain, (e - b + jobs - 1) / jobs);
        // On STDThread outside any vtkSMPTools loop, the persistent pool (same jobs, same threads).
        if (std::strcmp(vtkSMPTools::GetBackend(), "STDThread") == 0 &&
          !vtkSMPTools::IsParallelScope() &&
          vtkRidgeValleyThreadPool::For(b, e, g, static_cast<int>(threads), body))
        {
          return;
        }
        // An exception must not leave a vtkSMPTools worker thread (std::terminate): the first one
        // is kept and rethrown here, on the calling thread, once the loop is over.
        std::exception_ptr error;
        std::mutex errorMutex;
        vtkSMPTools::For(static_cast<vtkIdType>(b), static_cast<vtkIdType>(e),
          static_cast<vtkIdType>(g),
          [&](vtkIdType i0, vtkIdType i1)
          {
            try
            {
              body(static_cast<std::size_t>(i0), static_cast<std::size_t>(i1));
            }
            catch (...)
            {
              std::lock_guard<std::mutex> lock(errorMutex);
              if (!error)
              {
                error = std::current_exception();
              }
            }
          });
        if (error)
        {
          std::rethrow_exception(error);
        }
      });
  };
  if (algorithm)
  {
    ctx.Progress = [algorithm, begin, end](double f)
    { algorithm->UpdateProgress(begin + (end - begin) * f); };
    // CheckAbort() also sees an abort of a container algorithm (vtkRidgeValleyLines) and flags the
    // output as aborted for the executive.
    ctx.AbortRequested = [algorithm]() { return algorithm->CheckAbort(); };
  }
  return ctx;
}
} // namespace vtkRidgeValleyExecution

#endif
