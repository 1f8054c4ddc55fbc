// SPDX-License-Identifier: BSD-3-Clause
// Test driver: GTest with RidgeValley's VTK message policy and threads on (STDThread backend).
#include "rvTestUtilities.h"

#include "vtkSMPTools.h"

#include <gtest/gtest.h>

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  rvtest::InstallVTKMessagePolicy();
  vtkSMPTools::SetBackend("STDThread");
  return RUN_ALL_TESTS();
}
