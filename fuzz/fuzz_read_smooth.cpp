// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// libFuzzer target over what the tool does with a file it did not make: read it (the
// first byte picks the format, and whether the output is written as triangles), make its
// working copy, smooth it and write the result in the same format. Any outcome but a
// written file with finite positions or a File_error is a finding.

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
  const std::string out = path + ".out" + extensions[data[0] % 4];
  try
  {
    const fpsmooth::Mesh_file file = fpsmooth::read_mesh_file(path);
    fpsmooth::Working_copy copy = fpsmooth::make_working_copy(path, file.points, file.polygons);
    if(copy.mesh.num_faces() <= 20000)
    {
      PMP::feature_preserving_smoothing(copy.mesh, CGAL::parameters::number_of_iterations(3));
      for(const auto& p : fpsmooth::file_positions(copy, file.points))
        if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
          std::abort();
      fpsmooth::Write_options options;
      options.triangles = (data[0] & 4) != 0;
      fpsmooth::write_mesh_file_atomically(file, copy, out, options);
    }
  }
  catch(const fpsmooth::File_error&)
  {
  }
  std::remove(path.c_str());
  std::remove(out.c_str());
  return 0;
}
