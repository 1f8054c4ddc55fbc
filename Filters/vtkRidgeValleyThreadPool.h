// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRidgeValleyThreadPool.h
 * @brief (private) a persistent pool of threads for the filters' parallel loops on the STDThread
 * backend.
 *
 * VTK 9.2's STDThread backend starts its threads for every vtkSMPTools::For call, a cost that the
 * solver's loops (five per conjugate-gradient iteration) pay hundreds of times per fit. The pool
 * keeps its threads waiting between calls. It serves one caller at
 * a time: a call made while another caller's loop runs, or from inside a pool job, is refused
 * (For returns false) and the caller takes vtkSMPTools' path instead. The threads are started at
 * the first call and again when the requested count or the process (after fork) changes; they are
 * never joined (the pool lives until the process ends). An exception thrown by a job is rethrown
 * to the caller once every job has ended.
 */
#ifndef vtkRidgeValleyThreadPool_h
#define vtkRidgeValleyThreadPool_h

#include <cstddef>
#include <functional>

namespace vtkRidgeValleyThreadPool
{
using RangeBody = std::function<void(std::size_t begin, std::size_t end)>;

/**
 * Calls body on the jobs [begin + j grain, min(end, begin + (j + 1) grain)) of [begin, end) on
 * `threads` threads (the calling thread is one of them) and returns true when all have run; returns
 * false without running any when the pool is busy or the call is nested in a job.
 */
bool For(std::size_t begin, std::size_t end, std::size_t grain, int threads, const RangeBody& body);
} // namespace vtkRidgeValleyThreadPool

#endif
