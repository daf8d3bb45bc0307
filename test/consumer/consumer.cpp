// Smooths a noisy octahedron-like mesh with the installed headers and checks that
// the call ran and moved the raised vertex back toward the others, with a parameter of the
// package's own.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>

#include <cstdlib>
#include <iostream>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

int main()
{
  Mesh mesh;
  // a 3 x 3 grid in z = 0 whose centre vertex is raised
  Mesh::Vertex_index v[4][4];
  for(int j = 0; j < 4; ++j)
    for(int i = 0; i < 4; ++i)
      v[i][j] = mesh.add_vertex(K::Point_3(i, j, (i == 1 && j == 1) ? 0.5 : 0.0));
  for(int j = 0; j < 3; ++j)
    for(int i = 0; i < 3; ++i)
    {
      mesh.add_face(v[i][j], v[i + 1][j], v[i + 1][j + 1]);
      mesh.add_face(v[i][j], v[i + 1][j + 1], v[i][j + 1]);
    }
  const double before = mesh.point(v[1][1]).z();
  // one raised vertex is no measurable noise, so the automatic bound would keep it: give one
  const auto result = PMP::feature_preserving_smoothing(
    mesh, PMP::denoising_parameters::displacement_bound(1.0).number_of_iterations(10));
  const double after = mesh.point(v[1][1]).z();
  std::cout << "consumer: " << result.iterations << " iterations, raised vertex " << before << " -> " << after << "\n";
  return (result.iterations == 10 && after < before) ? EXIT_SUCCESS : EXIT_FAILURE;
}
