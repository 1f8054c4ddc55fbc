// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: rv::ReadPLY and rv::ReadOFF (the parsers of Filters/Core/rvMeshFile, VTK-free)
// on every input. Built with clang -fsanitize=fuzzer,address,undefined by run-libfuzzer.sh.
#include "rvMeshFile.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const char* bytes = reinterpret_cast<const char*>(data);
  for (auto* read : { &rv::ReadPLY, &rv::ReadOFF })
  {
    rv::MeshFileData mesh;
    std::string error;
    if (!read(bytes, size, mesh, error))
    {
      if (error.empty())
        __builtin_trap(); // a failure must say why
      continue;
    }
    // A success is a consistent mesh: ids in range, offsets increasing, normals per point.
    const std::int64_t n = mesh.NumberOfPoints();
    if (mesh.Points.size() != 3 * static_cast<std::size_t>(n) ||
      (!mesh.Normals.empty() && mesh.Normals.size() != mesh.Points.size()))
      __builtin_trap();
    for (const auto* cells : { &mesh.PolygonConnectivity, &mesh.StripConnectivity })
      for (std::int64_t id : *cells)
        if (id < 0 || id >= n)
          __builtin_trap();
    for (const auto* offsets : { &mesh.PolygonOffsets, &mesh.StripOffsets })
      for (std::size_t k = 1; k < offsets->size(); ++k)
        if ((*offsets)[k] < (*offsets)[k - 1] + 3)
          __builtin_trap();
  }
  return 0;
}
