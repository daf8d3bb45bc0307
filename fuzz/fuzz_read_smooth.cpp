// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target over what the tool does with a file it did not make: read it (the
// first byte picks the format and --triangulate), then smooth what was accepted. Any
// outcome but a mesh with finite positions or a File_error is a finding.

#include "mesh_io.h"

#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace PMP = CGAL::Polygon_mesh_processing;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1)
    return 0;
  static const char* const extensions[] = {".off", ".obj", ".ply", ".stl"};
  const std::string path = "/tmp/fpsmooth_fuzz_" + std::to_string(::getpid()) + extensions[data[0] % 4];
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  fpsmooth::Read_options options;
  options.triangulate = (data[0] & 4) != 0;
  try
  {
    fpsmooth::Mesh mesh = fpsmooth::read_triangle_mesh(path, options);
    if(mesh.num_faces() <= 20000)
    {
      PMP::feature_preserving_smoothing(mesh, CGAL::parameters::number_of_iterations(3));
      for(auto v : mesh.vertices())
        if(!std::isfinite(mesh.point(v).x()) || !std::isfinite(mesh.point(v).y()) || !std::isfinite(mesh.point(v).z()))
          std::abort();
    }
  }
  catch(const fpsmooth::File_error&)
  {
  }
  std::remove(path.c_str());
  return 0;
}
