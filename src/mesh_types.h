// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef FPSMOOTH_MESH_TYPES_H
#define FPSMOOTH_MESH_TYPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include "file_error.h"

#include <stdexcept>
#include <string>

namespace fpsmooth {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Mesh = CGAL::Surface_mesh<Point>;

// A request the tool refuses before touching any file (exit code 1).
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

} // namespace fpsmooth

#endif
