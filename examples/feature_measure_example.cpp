// Reading the per-face feature measure s (eq. 7 of the paper) out of the smoothing through
// the face_feature_measure_map named parameter, and showing it as face colours: faces on
// sharp edges and corners (large s) come out red, smooth parts blue. The PLY file keeps
// the colours, which mesh viewers display.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/IO/Color.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Face_index face_descriptor;

namespace PMP = CGAL::Polygon_mesh_processing;
namespace FPS = PMP::denoising_parameters;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");

  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh) || mesh.is_empty())
  {
    std::cerr << "Invalid input: " << filename << std::endl;
    return EXIT_FAILURE;
  }

  auto measure = mesh.add_property_map<face_descriptor, double>("f:feature_measure", 0.).first;
  const auto result = PMP::feature_preserving_smoothing(mesh, FPS::face_feature_measure_map(measure));

  // s spans a few orders of magnitude: colour by rank against the sigma that was used
  std::vector<double> values(measure.begin(), measure.end());
  std::sort(values.begin(), values.end());
  const double median = values[values.size() / 2];
  const auto above = std::size_t(values.end() - std::upper_bound(values.begin(), values.end(), result.sigma));
  std::cout << "feature measure s: median " << median << ", largest " << values.back() << "; sigma "
            << result.sigma << "; " << above << " of " << values.size() << " faces above sigma" << std::endl;

  auto color = mesh.add_property_map<face_descriptor, CGAL::IO::Color>("f:color").first;
  for(face_descriptor f : mesh.faces())
  {
    const double t = (std::min)(1.0, measure[f] / (2 * result.sigma)); // 0 smooth, 1 sharp
    color[f] = CGAL::IO::Color((unsigned char)(255 * t), 64, (unsigned char)(255 * (1 - t)));
  }
  std::ofstream out("feature_measure.ply", std::ios::binary);
  if(!CGAL::IO::write_PLY(out, mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "could not write feature_measure.ply" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "Done! Face colours written to feature_measure.ply" << std::endl;
  return EXIT_SUCCESS;
}
