// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef FPSMOOTH_SOUP_CHECK_H
#define FPSMOOTH_SOUP_CHECK_H

#include "face_list.h"

#include <cstddef>
#include <vector>

namespace fpsmooth {

// Whether the polygons (indices into `number_of_points` points, all in range) describe
// an oriented manifold polygon mesh, with the answer of CGAL's
// PMP::is_polygon_soup_a_polygon_mesh(): every polygon has at least three distinct
// vertices, no oriented edge is used twice, and the polygons around every vertex form a
// single fan. CGAL's check builds a std::set of edges and a vector per vertex, the peak of
// memory of a whole smoothing run; this one walks flat lists of the corners at each
// vertex, where a repeated oriented edge shows as two corners leaving it towards the
// same vertex (doc/performance.md, "Measurements behind the code").
bool is_polygon_soup_a_polygon_mesh(const std::vector<std::vector<std::size_t>>& polygons,
                                    std::size_t number_of_points);
bool is_polygon_soup_a_polygon_mesh(const Face_list& polygons, std::size_t number_of_points);

} // namespace fpsmooth

#endif
