// Sharp edges found by CGAL's detect_sharp_edges() kept as constraints: normals are never
// averaged across them, and the corners where three or more of them meet never move.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Edge_index edge_descriptor;

namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  const double angle = argc > 2 ? std::stod(argv[2]) : 60;

  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "Invalid input: " << filename << std::endl;
    return EXIT_FAILURE;
  }

  auto is_sharp = get(CGAL::edge_is_feature, mesh);
  PMP::detect_sharp_edges(mesh, angle, is_sharp);

  // a corner: a vertex where three or more sharp edges meet
  auto is_corner = mesh.add_property_map<vertex_descriptor, bool>("v:corner", false).first;
  std::size_t sharp_edges = 0, corners = 0;
  for(vertex_descriptor v : mesh.vertices())
  {
    int incident = 0;
    for(auto h : CGAL::halfedges_around_target(v, mesh))
      incident += get(is_sharp, mesh.edge(h)) ? 1 : 0;
    is_corner[v] = incident >= 3;
    corners += is_corner[v] ? 1 : 0;
  }
  for(edge_descriptor e : mesh.edges())
    sharp_edges += get(is_sharp, e) ? 1 : 0;
  std::cout << sharp_edges << " edges sharper than " << angle << " degrees, " << corners << " corners" << std::endl;

  const std::vector<K::Point_3> before(mesh.points().begin(), mesh.points().end());

  PMP::feature_preserving_smoothing(mesh, CGAL::parameters::edge_is_constrained_map(is_sharp)
                                                           .vertex_is_constrained_map(is_corner));

  for(vertex_descriptor v : mesh.vertices())
    if(is_corner[v] && mesh.point(v) != before[v])
    {
      std::cerr << "a corner moved" << std::endl;
      return EXIT_FAILURE;
    }
  CGAL::IO::write_polygon_mesh("sharp_edges_smoothed.off", mesh, CGAL::parameters::stream_precision(17));
  std::cout << "Done! Written to sharp_edges_smoothed.off" << std::endl;
  return EXIT_SUCCESS;
}
