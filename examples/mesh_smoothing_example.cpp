// CGAL's examples/Polygon_mesh_processing/mesh_smoothing_example.cpp, with
// feature_preserving_smoothing() in place of angle_and_area_smoothing(): the same call,
// the same named parameters (use_safety_constraints is CGAL's and is simply ignored).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel     K;
typedef CGAL::Surface_mesh<K::Point_3>                          Mesh;

typedef boost::graph_traits<Mesh>::edge_descriptor              edge_descriptor;

namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/anchor_dense.off");

  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(filename, mesh))
  {
    std::cerr << "Invalid input." << std::endl;
    return 1;
  }

  // Constrain edges with a dihedral angle over 60°
  typedef boost::property_map<Mesh, CGAL::edge_is_feature_t>::type EIFMap;
  EIFMap eif = get(CGAL::edge_is_feature, mesh);
  PMP::detect_sharp_edges(mesh, 60, eif);

  int sharp_counter = 0;
  for(edge_descriptor e : edges(mesh))
    if(get(eif, e))
      ++sharp_counter;

  std::cout << sharp_counter << " sharp edges" << std::endl;

  const unsigned int nb_iterations = (argc > 2) ? std::atoi(argv[2]) : 10;

  std::cout << "Smoothing mesh... (" << nb_iterations << " iterations)" << std::endl;

  // Smooth with feature-preserving normal filtering, sharp edges kept as constraints
  PMP::feature_preserving_smoothing(mesh, CGAL::parameters::number_of_iterations(nb_iterations)
                                                           .use_safety_constraints(false) // authorize all moves
                                                           .edge_is_constrained_map(eif));

  CGAL::IO::write_polygon_mesh("mesh_smoothed.off", mesh, CGAL::parameters::stream_precision(17));

  std::cout << "Done!" << std::endl;

  return EXIT_SUCCESS;
}
