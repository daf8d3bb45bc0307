// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "noise.h"

#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <cmath>
#include <random>

namespace PMP = CGAL::Polygon_mesh_processing;

namespace fpsmooth {
namespace {

// Standard normal deviates by Box-Muller over a fixed generator: unlike
// std::normal_distribution, the sequence is the same with every standard library.
class Gaussian
{
public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}
  double operator()()
  {
    const double two_pi = 6.283185307179586;
    const double u1 = (double(engine_() >> 11) + 1.0) * 0x1.0p-53; // in (0, 1]
    const double u2 = double(engine_() >> 11) * 0x1.0p-53;         // in [0, 1)
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(two_pi * u2);
  }

private:
  std::mt19937_64 engine_;
};

Vector random_unit_vector(Gaussian& gaussian)
{
  for(;;)
  {
    const Vector v(gaussian(), gaussian(), gaussian());
    const double l = std::sqrt(v.squared_length());
    if(l > 1e-12)
      return v / l;
  }
}

} // namespace

void add_gaussian_noise(Mesh& mesh, double level, double edge_length, std::uint64_t seed,
                        Noise_direction direction)
{
  auto normals = mesh.add_property_map<Mesh::Vertex_index, Vector>("v:fpsmooth_noise_normal", CGAL::NULL_VECTOR).first;
  if(direction == Noise_direction::NORMAL)
    PMP::compute_vertex_normals(mesh, normals);
  Gaussian gaussian(seed);
  const double deviation = level * edge_length;
  for(auto v : mesh.vertices())
  {
    const Vector d = direction == Noise_direction::NORMAL ? normals[v] : random_unit_vector(gaussian);
    mesh.point(v) = mesh.point(v) + (deviation * gaussian()) * d;
  }
  mesh.remove_property_map(normals);
}

} // namespace fpsmooth
