// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef FPSMOOTH_DEMO_CUBE_H
#define FPSMOOTH_DEMO_CUBE_H

#include "mesh_types.h"

namespace fpsmooth {

// The cube of the paper's Fig. 1: side 1, each side split into n x n quads, each quad
// into two triangles, outward oriented, a closed manifold.
Mesh make_grid_cube(int n);

} // namespace fpsmooth

#endif
