// A smoothing loop of one's own, composed from the package's building blocks: the same
// steps as feature_preserving_smoothing() (1-ring neighbourhoods, mean and nearest
// normals, feature measure, blend, vertex update), spelled out so that any step can be
// swapped. Here the loop is checked against the library call it reproduces.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/face_feature_measure.h>
#include <CGAL/Polygon_mesh_processing/face_neighborhoods.h>
#include <CGAL/Polygon_mesh_processing/face_normal_filters.h>
#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/fit_vertices_to_face_normals.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Face_index face_descriptor;

namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  const unsigned int iterations = 10;

  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "Invalid input: " << filename << std::endl;
    return EXIT_FAILURE;
  }
  Mesh reference = mesh;

  auto normals = mesh.add_property_map<face_descriptor, K::Vector_3>("f:normal").first;
  auto means = mesh.add_property_map<face_descriptor, K::Vector_3>("f:mean").first;
  auto nearest = mesh.add_property_map<face_descriptor, K::Vector_3>("f:nearest").first;
  auto targets = mesh.add_property_map<face_descriptor, K::Vector_3>("f:target").first;
  auto measures = mesh.add_property_map<face_descriptor, double>("f:s").first;

  // N(T) depends on connectivity only: computed once
  const auto neighborhoods = PMP::compute_face_neighborhoods(mesh);
  double sigma = 0;
  for(unsigned int i = 0; i < iterations; ++i)
  {
    PMP::compute_face_normals(mesh, normals);
    PMP::mean_filter_face_normals(mesh, neighborhoods, normals, means);        // eqs. 2-3
    PMP::nearest_filter_face_normals(neighborhoods, normals, nearest);         // eq. 9
    PMP::compute_face_feature_measures(neighborhoods, normals, measures);      // eqs. 7-8
    if(i == 0) // the automatic sigma is chosen once, from the input
      sigma = PMP::automatic_feature_sigma(neighborhoods, measures, normals);
    PMP::feature_weighted_filter_face_normals(neighborhoods, means, nearest, measures, sigma,
                                              targets);                        // eqs. 10-11
    PMP::fit_vertices_to_face_normals(mesh, targets);                          // eqs. 4-6
  }

  // the library call runs the same loop: the paper's method, one filter pass per vertex
  // update with the nearest normal, no tangential relaxation or fold untangling, area
  // weights in the vertex update and no displacement bound (the default runs two passes, a
  // second feature-weighted pass over `targets`, blends the mean with the near mean, weighs
  // the faces by their area to the power 3/4, relaxes the vertices tangentially, untangles
  // folded faces and bounds their moves by the estimated noise level)
  const auto result = PMP::feature_preserving_smoothing(
    reference, PMP::denoising_parameters::number_of_iterations(iterations).normal_filter_iterations(1)
                 .tangential_smoothing(0.0)
                 .fold_untangling(0.0)
                 .near_mean(false)
                 .vertex_area_exponent(1.0)
                 .displacement_bound(std::numeric_limits<double>::infinity()));

  double largest_difference = 0;
  for(Mesh::Vertex_index v : mesh.vertices())
    largest_difference = (std::max)(largest_difference, std::sqrt(CGAL::squared_distance(mesh.point(v),
                                                                                         reference.point(v))));
  std::cout << "sigma: own loop " << sigma << ", library " << result.sigma << std::endl;
  std::cout << "largest vertex difference between the two: " << largest_difference << std::endl;
  const CGAL::Bbox_3 box = PMP::bbox(mesh);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  if(largest_difference > 1e-9 * diagonal)
    return EXIT_FAILURE;
  std::cout << "Done!" << std::endl;
  return EXIT_SUCCESS;
}
