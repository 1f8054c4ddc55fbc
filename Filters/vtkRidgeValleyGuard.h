// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRidgeValleyGuard.h
 * @brief (private) a filter that runs out of memory reports it instead of taking its application down
 *
 * Every RidgeValley algorithm's RequestData is Run(this, outputVector, body, controller). An
 * exception that escapes body (std::bad_alloc where an allocation fails, e.g. under `ulimit -v` or
 * with a mesh too large for the machine; a std::system_error EAGAIN or ENOMEM where a thread cannot
 * be started; any other std::exception) becomes one error of the algorithm and empty outputs, as for
 * any input it cannot use, and the executive carries on: ParaView, pvpython and the command line see
 * an error, never an abort. The core's loops rethrow on the calling thread what a
 * worker thread threw (vtkRidgeValleyExecution, vtkRidgeValleyThreadPool). The message of an
 * allocation failure starts with vtkRidgeValleyMessages::OutOfMemory.
 *
 * Distributed runs (`controller` with more than one process): a rank that fails here has left its
 * stage between two collective exchanges, in which the other ranks would then wait for ever. It
 * reports the error, adds that it ends the run, and exits with status 3 (std::_Exit); mpirun then
 * ends the other ranks.
 */
#ifndef vtkRidgeValleyGuard_h
#define vtkRidgeValleyGuard_h

#include "vtkRidgeValleyDistributed.h"
#include "vtkRidgeValleyMessages.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkInformationVector.h"
#include "vtkSetGet.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>
#include <system_error>

namespace vtkRidgeValleyGuard
{
template <typename Body>
int Run(vtkAlgorithm* algorithm, vtkInformationVector* outputVector, Body&& body,
  vtkMultiProcessController* controller = nullptr)
{
  bool outOfMemory = false;
  std::string what;
  try
  {
    return body();
  }
  catch (const std::bad_alloc&)
  {
    outOfMemory = true;
  }
  catch (const std::system_error& e)
  {
    // A thread that cannot be started for want of memory (its stack): EAGAIN or ENOMEM.
    outOfMemory = e.code() == std::errc::resource_unavailable_try_again ||
      e.code() == std::errc::not_enough_memory;
    what = e.what();
  }
  catch (const std::exception& e)
  {
    what = e.what();
  }
  // The stack is unwound: what body held is freed, so reporting can allocate again.
  for (int i = 0; outputVector && i < outputVector->GetNumberOfInformationObjects(); ++i)
  {
    if (vtkDataObject* output = vtkDataObject::GetData(outputVector, i))
    {
      output->Initialize();
    }
  }
  const bool distributed = vtkRidgeValleyDistributed::Active(controller) != nullptr;
  const char* outcome = distributed
    ? "; this rank ends the distributed run (the other ranks would wait for it)."
    : "; the output is empty.";
  if (outOfMemory)
  {
    vtkErrorWithObjectMacro(algorithm, << vtkRidgeValleyMessages::OutOfMemory
                                       << ": an allocation failed while processing the input (a "
                                          "limit on this process's memory, or a mesh too large for "
                                          "it)"
                                       << outcome);
  }
  else
  {
    vtkErrorWithObjectMacro(algorithm, << "Internal error: " << what << outcome);
  }
  if (distributed)
  {
    std::fflush(stdout);
    std::fflush(stderr);
    std::_Exit(3);
  }
  return 1;
}
} // namespace vtkRidgeValleyGuard

#endif
