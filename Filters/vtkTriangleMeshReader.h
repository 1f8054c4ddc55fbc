// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkTriangleMeshReader
 * @brief   reads a surface mesh from .ply, .obj, .stl, .vtp, .vtk or .off, chosen by file extension
 *
 * One reader for the formats scanned meshes come in. .ply files with a `tristrips` element (as Cyberware
 * and Stanford scans use, e.g. igea.ply), which vtkPLYReader does not read, are parsed here (ASCII and
 * binary, both endiannesses; strips separated by -1) and returned as triangle strips; other .ply files
 * go to vtkPLYReader. .off (ASCII) is parsed here; .obj, .stl, .vtp and legacy .vtk use VTK's readers.
 *
 * Unreadable, unknown or malformed files give a vtkErrorMacro naming the file and the problem, and an
 * empty output.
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

  std::string FileName;

private:
  vtkTriangleMeshReader(const vtkTriangleMeshReader&) = delete;
  void operator=(const vtkTriangleMeshReader&) = delete;
};

#endif
