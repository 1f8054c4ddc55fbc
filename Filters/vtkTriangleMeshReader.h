// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTriangleMeshReader
 * @brief   reads a surface mesh from .ply, .obj, .stl, .vtp, .vtk or .off, chosen by file extension
 *
 * One reader for the formats scanned meshes come in. .ply (all of PLY 1.0, including the `tristrips`
 * element of Cyberware and Stanford scans such as igea.ply) and ascii .off are parsed here by
 * rv::ReadPLY and rv::ReadOFF (rvMeshFile.h): points, PLY normals (nx, ny, nz, as the "Normals"
 * array), polygons and triangle strips. .obj, .stl, .vtp and legacy .vtk use VTK's readers; for
 * legacy .vtk every count in the file is first checked against the file's size. VTK's readers run
 * in a child process (fork) that hands the mesh back through a temporary file in TMPDIR (or /tmp),
 * so that one that crashes or aborts on a corrupt file gives this reader's error instead of ending
 * the caller.
 *
 * Only regular files are read (a FIFO or a device could be endless); .ply, .off, .vtk and .vtp are
 * read into memory whole first. Unreadable, unknown or malformed files give one vtkErrorMacro naming the file and
 * the reason, and an empty output; nothing the file declares is allocated before it is checked
 * against the file's size.
 *
 * Pieces: asked for piece p > 0 of several (a distributed pipeline), the output is empty; piece 0 is
 * the whole mesh, for a downstream vtkRedistributeDataSetFilter to spread.
 */
#ifndef vtkTriangleMeshReader_h
#define vtkTriangleMeshReader_h

#include "RidgeValleyFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for std::string

class RIDGEVALLEYFILTERS_EXPORT vtkTriangleMeshReader : public vtkPolyDataAlgorithm
{
public:
  static vtkTriangleMeshReader* New();
  vtkTypeMacro(vtkTriangleMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);

  /// True if the extension is one this reader handles.
  static bool IsSupported(const std::string& fileName);

protected:
  vtkTriangleMeshReader();
  ~vtkTriangleMeshReader() override = default;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work, which RequestData runs under vtkRidgeValleyGuard.
  int Process(vtkInformation*, vtkInformationVector**, vtkInformationVector*);

  std::string FileName;

private:
  vtkTriangleMeshReader(const vtkTriangleMeshReader&) = delete;
  void operator=(const vtkTriangleMeshReader&) = delete;
};

#endif
