// Smoothing only a patch: the faces within a ball. Vertices of the patch's border, which
// also belong to faces outside it, stay where they are, and so does the rest of the mesh.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Face_index face_descriptor;
typedef Mesh::Vertex_index vertex_descriptor;

namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  const std::string filename = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");

  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(filename, mesh) || !CGAL::is_triangle_mesh(mesh) || mesh.is_empty())
  {
    std::cerr << "Invalid input: " << filename << std::endl;
    return EXIT_FAILURE;
  }

  // the patch: faces whose first vertex lies within a quarter of the diagonal of the first vertex
  const CGAL::Bbox_3 box = PMP::bbox(mesh);
  const double radius = 0.25 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                         CGAL::square(box.zmax() - box.zmin()));
  const K::Point_3 center = mesh.point(*mesh.vertices().begin());
  std::vector<face_descriptor> patch;
  auto in_patch = mesh.add_property_map<vertex_descriptor, bool>("v:in_patch", true).first;
  for(face_descriptor f : mesh.faces())
  {
    const bool inside = CGAL::squared_distance(mesh.point(mesh.target(mesh.halfedge(f))), center) < radius * radius;
    if(inside)
      patch.push_back(f);
    else
      for(vertex_descriptor v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        in_patch[v] = false; // a vertex with a face outside the patch is not free
  }
  std::cout << patch.size() << " of " << mesh.number_of_faces() << " faces in the patch" << std::endl;

  const std::vector<K::Point_3> before(mesh.points().begin(), mesh.points().end());
  PMP::feature_preserving_smoothing(patch, mesh, CGAL::parameters::number_of_iterations(10));

  std::size_t moved_inside = 0;
  for(vertex_descriptor v : mesh.vertices())
  {
    const bool moved = mesh.point(v) != before[v];
    if(moved && !in_patch[v])
    {
      std::cerr << "a vertex outside the patch moved" << std::endl;
      return EXIT_FAILURE;
    }
    moved_inside += moved ? 1 : 0;
  }
  std::cout << moved_inside << " vertices moved, all inside the patch" << std::endl;
  CGAL::IO::write_polygon_mesh("patch_smoothed.off", mesh, CGAL::parameters::stream_precision(17));
  std::cout << "Done! Written to patch_smoothed.off" << std::endl;
  return EXIT_SUCCESS;
}
