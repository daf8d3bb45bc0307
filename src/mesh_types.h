// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef FPSMOOTH_MESH_TYPES_H
#define FPSMOOTH_MESH_TYPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <stdexcept>
#include <string>

namespace fpsmooth {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;

// A failure about a file or its contents: the tool prints it and exits with code 2.
// Bytes of the file quoted in the reason are shown printable, so a hostile file cannot
// put control characters on the user's terminal.
struct File_error : std::runtime_error
{
  File_error(const std::string& file, const std::string& reason)
    : std::runtime_error(file + ": " + printable(reason))
  {}

  static std::string printable(std::string text)
  {
    for(char& c : text)
      if(static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
        c = '?';
    return text;
  }
};

// A request the tool refuses before touching any file (exit code 1).
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

} // namespace fpsmooth

#endif
