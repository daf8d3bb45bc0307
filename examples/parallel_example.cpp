// The parallel call: the same function with CGAL::Parallel_if_available_tag runs its
// filters, feature measure and vertex update with TBB when CGAL is linked with it, and
// gives the very same mesh as the sequential call, bit for bit.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Real_timer.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");

  Mesh sequential;
  if(!PMP::IO::read_polygon_mesh(filename, sequential) || !CGAL::is_triangle_mesh(sequential))
  {
    std::cerr << "Invalid input: " << filename << std::endl;
    return EXIT_FAILURE;
  }
  Mesh parallel = sequential;

  CGAL::Real_timer timer;
  timer.start();
  PMP::feature_preserving_smoothing(sequential);
  const double sequential_time = timer.time();
  timer.reset();
  PMP::feature_preserving_smoothing<CGAL::Parallel_if_available_tag>(parallel);
  const double parallel_time = timer.time();

#ifdef CGAL_LINKED_WITH_TBB
  std::cout << "parallel (TBB)";
#else
  std::cout << "parallel (TBB not linked: sequential)";
#endif
  std::cout << ": " << parallel_time << " s, sequential: " << sequential_time << " s" << std::endl;

  for(Mesh::Vertex_index v : sequential.vertices())
    if(sequential.point(v) != parallel.point(v))
    {
      std::cerr << "the parallel result differs from the sequential one" << std::endl;
      return EXIT_FAILURE;
    }
  std::cout << "Done! Both results are identical." << std::endl;
  return EXIT_SUCCESS;
}
