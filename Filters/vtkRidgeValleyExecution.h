// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRidgeValleyExecution.h
 * @brief (private) binds the numerical core's ExecutionContext to vtkSMPTools and a vtkAlgorithm.
 *
 * Threads come from vtkSMPTools, so the backend the application chose applies (in this VTK build the
 * default backend is Sequential; the command-line tool and the tests select STDThread). Progress is
 * mapped into [begin, end] of the algorithm's progress and reported from the calling thread; abort is
 * the algorithm's CheckAbort() (its AbortExecute flag or its container's), polled from that thread.
 */
#ifndef vtkRidgeValleyExecution_h
#define vtkRidgeValleyExecution_h

#include "rvExecution.h"

#include "vtkAlgorithm.h"
#include "vtkSMPTools.h"

#include <algorithm>

namespace vtkRidgeValleyExecution
{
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
    constexpr std::size_t JobsPerThread = 16;
    const std::size_t threads =
      static_cast<std::size_t>(std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads()));
    const std::size_t jobs = JobsPerThread * threads;
    grain = std::max(grain, (e - b + jobs - 1) / jobs);
    vtkSMPTools::For(static_cast<vtkIdType>(b), static_cast<vtkIdType>(e),
      static_cast<vtkIdType>(grain), [&body](vtkIdType i0, vtkIdType i1)
      { body(static_cast<std::size_t>(i0), static_cast<std::size_t>(i1)); });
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
