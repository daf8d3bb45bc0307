// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The feature measure s of eqs. 7-8 made visible: per-face values written as colours a
// viewer shows, and the histogram of the paper's Fig. 4.
#ifndef FPSMOOTH_FEATURE_OUTPUT_H
#define FPSMOOTH_FEATURE_OUTPUT_H

#include "mesh_types.h"

#include <string>
#include <vector>

namespace fpsmooth {

// s of every face of `mesh` (in face-index order) computed from its current normals, and
// the automatic sigma of those measures.
struct Face_feature_measures
{
  std::vector<double> values;
  double automatic_sigma = 0;
};
Face_feature_measures measure_features(const Mesh& mesh);

// Writes `mesh` with one value per face, atomically, in the format of `path`'s extension:
// .ply (ASCII, face colours red/green/blue from a blue-to-red ramp of value / largest
// value, and the value itself as the face property "quality", which MeshLab reads) or
// .vtk (legacy ASCII polydata with the value as cell data "feature_measure", for
// ParaView and VTK). Throws File_error for another extension or a failed write;
// check_face_values_path() checks that before any work is done.
void check_face_values_path(const std::string& path);
void write_face_values(const Mesh& mesh, const std::vector<double>& values, const std::string& path);

// Writes the histogram of `values` normalised to 0..100 (100 = the largest), with
// `sigma` marked on the same scale, as an SVG image (the paper's Fig. 4), atomically.
void write_histogram_svg(const std::vector<double>& values, double sigma, const std::string& path);

} // namespace fpsmooth

#endif
