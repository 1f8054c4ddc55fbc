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

namespace vtkRidgeValleyExecution
{
inline rv::ExecutionContext Make(vtkAlgorithm* algorithm, double begin = 0.0, double end = 1.0)
{
  rv::ExecutionContext ctx;
  ctx.ParallelFor = [](std::size_t b, std::size_t e, std::size_t grain,
                      const rv::ExecutionContext::RangeBody& body)
  {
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
