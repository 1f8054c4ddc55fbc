// SPDX-License-Identifier: BSD-3-Clause
// The command line's line files: the lines of vtkRidgeValleyLines in the format a file name's
// extension names, and the per-line statistics table. Every file is written whole or not at all
// (rvapp::WriteAtomically); on failure `error` reads "cannot write FILE: REASON".
#ifndef rvLineFiles_h
#define rvLineFiles_h

#include <string>

class vtkPolyData;

namespace rvapp
{
/// True for the extensions WriteLines writes: .vtp .vtk .ply .obj .csv (any case), or none (.vtp,
/// e.g. /dev/stdout).
bool IsLineFormat(const std::string& file);

/**
 * The lines (FeatureType, Strength, LineId cell arrays; Curvature point array) as
 * - .vtp: VTK XML, every array (raw appended, LZ4);
 * - .vtk: legacy VTK, binary, every array;
 * - .obj: `v` points and `l` polylines (no arrays);
 * - .ply: binary little-endian; element vertex (x, y, z, curvature: double), element edge
 *   (vertex1, vertex2: int; feature_type: uchar, 1 ridge 2 valley; line_id: int; strength: double),
 *   one edge per polyline segment;
 * - .csv: header LineId,FeatureType,Strength,x,y,z,Curvature and one row per point of every
 *   polyline, in order (a junction point appears in each polyline it ends).
 */
bool WriteLines(vtkPolyData* lines, const std::string& file, std::string& error);

/// Any poly data as .vtp (raw appended, LZ4).
bool WriteVTP(vtkPolyData* data, const std::string& file, std::string& error);

/// One CSV row per line (LineId): LineId, FeatureType (ridge/valley), Strength, Length,
/// MeanAbsCurvature (|k| averaged over the length), MaxAbsCurvature, Points.
bool WriteLineStatistics(vtkPolyData* lines, const std::string& file, std::string& error);
} // namespace rvapp

#endif
