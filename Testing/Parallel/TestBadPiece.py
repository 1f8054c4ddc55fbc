# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch under MPI: one rank's piece with a cell id out of range must end every rank's run with an
error and an empty output, not hang the others in a collective.

Usage: mpirun -np R pvbatch TestBadPiece.py PLUGIN MESH
The mesh is read on rank 0 and spread by RedistributeDataSet; a programmable filter then puts the
id 10^9 into the first cell of rank 1's piece, and RidgeValleyLines runs with its defaults.
"""
import sys

from paraview.simple import (LoadPlugin, OpenDataFile, ProgrammableFilter,  # noqa: F401
                             RedistributeDataSet)

LoadPlugin(sys.argv[1], remote=False, ns=globals())
reader = OpenDataFile(sys.argv[2])
pieces = RedistributeDataSet(Input=reader)
corrupt = ProgrammableFilter(Input=pieces)
corrupt.OutputDataSetType = "Same as Input"
corrupt.Script = """
from vtkmodules.vtkParallelCore import vtkMultiProcessController
controller = vtkMultiProcessController.GetGlobalController()
out = self.GetOutputDataObject(0)
out.DeepCopy(self.GetInputDataObject(0, 0))
if controller.GetLocalProcessId() == 1 and out.GetNumberOfCells() > 0:
    out.GetCells().GetConnectivityArray().SetValue(0, 10**9)
"""
lines = RidgeValleyLines(Input=corrupt)  # noqa: F821
lines.UpdatePipeline()
print("bad piece run ended: %d lines" % lines.GetDataInformation().GetNumberOfCells())
