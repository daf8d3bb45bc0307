// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a file carries besides positions comes back through the fpsmooth binary as it was:
// every PLY element and property in each encoding, the vertices and faces of a
// non-manifold input, the polygons of a polygon mesh. Each file is written, smoothed by
// the real binary, read back and compared value by value.

#include "mesh_io.h"
#include "off_file.h"
#include "ply_file.h"
#include "stl_file.h"
#include "temporary_folder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <utility>

namespace {

class File_attributes : public Temporary_folder_test
{
protected:
  int smooth(const std::string& in, const std::string& out, const std::string& options = "") const
  {
    const std::string command = std::string(FPSMOOTH_BINARY) + " smooth " + path(in) + " " + path(out) + " --quiet " +
                                options + " 2>" + path("stderr.txt");
    return std::system(command.c_str());
  }

  // Smooths the file `in` (written into the folder) into `out` and reads both: the
  // output keeps the input's faces as written and its last vertex, which no face uses,
  // where it was.
  std::pair<fpsmooth::Mesh_file, fpsmooth::Mesh_file> smooth_keeping_faces_and_unused_vertex(const std::string& in,
                                                                                            const std::string& out) const
  {
    EXPECT_EQ(smooth(in, out), 0) << slurp(path("stderr.txt"));
    std::pair<fpsmooth::Mesh_file, fpsmooth::Mesh_file> files{fpsmooth::read_mesh_file(path(in)),
                                                              fpsmooth::read_mesh_file(path(out))};
    EXPECT_EQ(files.second.polygons, files.first.polygons);
    EXPECT_EQ(files.second.points.size(), files.first.points.size());
    if(files.second.points.size() == files.first.points.size())
    {
      EXPECT_EQ(files.second.points.back(), files.first.points.back());
    }
    return files;
  }

  // A grid cube of `n` x `n` squares per side, each split in two, with noise of a quarter
  // of an edge in random directions (on so coarse a cube less reads as its own shape, and
  // the default call leaves it as it is): its points and its triangles.
  void noisy_cube(int n, std::vector<std::array<double, 3>>& points, fpsmooth::Polygons& triangles) const
  {
    std::mt19937 random(7);
    std::normal_distribution<double> noise(0.0, 0.25 / n);
    const fpsmooth::Mesh cube = fpsmooth::make_grid_cube(n);
    for(auto v : cube.vertices())
    {
      const auto& p = cube.point(v);
      points.push_back({{p.x() + noise(random), p.y() + noise(random), p.z() + noise(random)}});
    }
    for(auto f : cube.faces())
    {
      std::vector<std::size_t> t;
      for(auto v : vertices_around_face(cube.halfedge(f), cube))
        t.push_back(std::size_t(v));
      triangles.push_back(t);
    }
  }

  // An ASCII PLY of the noisy cube with colours, normals (unless `with_normals` is
  // false), quality, a custom double, face colours and labels, an extra element with a
  // list, comments and obj_info.
  std::string attributed_ply(bool with_normals = true) const
  {
    std::vector<std::array<double, 3>> points;
    fpsmooth::Polygons faces;
    noisy_cube(6, points, faces);
    std::ostringstream s;
    s.precision(9);
    s << "ply\nformat ascii 1.0\ncomment written by a scanner\nobj_info calibration 7\n";
    s << "element vertex " << points.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << (with_normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "")
      << "property uchar red\nproperty uchar green\n"
      << "property uchar blue\nproperty uchar alpha\nproperty float quality\nproperty double u\n";
    s << "element face " << faces.size() << "\nproperty list uchar int vertex_indices\nproperty uchar red\n"
      << "property int label\n";
    s << "element material 2\nproperty short id\nproperty list uchar float weights\ncomment after the elements\n"
      << "end_header\n";
    for(std::size_t v = 0; v < points.size(); ++v)
      s << float(points[v][0]) << " " << float(points[v][1]) << " " << float(points[v][2])
        << (with_normals ? " 0 0 1 " : " ") << v % 256
        << " " << (7 * v) % 256 << " 200 255 " << 0.5 * double(v) << " " << 1.0 / double(v + 3) << "\n";
    for(std::size_t f = 0; f < faces.size(); ++f)
      s << "3 " << faces[f][0] << " " << faces[f][1] << " " << faces[f][2] << " " << f % 256 << " " << -int(f)
        << "\n";
    s << "-3 2 0.25 0.75\n12 0\n";
    return s.str();
  }
};

// A noisy plane of `n` x `n` quads, bent along x: its points and its quads (corners
// numbered from 1, as OBJ numbers them).
struct Quad_plane
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 4>> quads;
};
Quad_plane bent_quad_plane(int n, unsigned seed)
{
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 0.02);
  Quad_plane plane;
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j)
      plane.points.push_back({{double(i), double(j), 0.015 * i * i + noise(random)}});
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
    {
      const int a = i * (n + 1) + j + 1;
      plane.quads.push_back({{a, a + n + 1, a + n + 2, a + 1}});
    }
  return plane;
}

// Every property of every item of `a` and `b` equal, except the vertex positions and
// normals.
void expect_same_except_vertices(const fpsmooth::Ply_file& a, const fpsmooth::Ply_file& b)
{
  ASSERT_EQ(a.elements.size(), b.elements.size());
  EXPECT_EQ(a.header_lines, b.header_lines);
  for(std::size_t e = 0; e < a.elements.size(); ++e)
  {
    const fpsmooth::Ply_element &x = a.elements[e], &y = b.elements[e];
    ASSERT_EQ(x.count, y.count);
    for(std::size_t p = 0; p < x.properties.size(); ++p)
    {
      const std::string& name = x.properties[p].name;
      const bool moved = e == a.vertex_element && (name == "x" || name == "y" || name == "z" || name == "nx" ||
                                                   name == "ny" || name == "nz");
      if(moved)
        continue;
      for(std::size_t i = 0; i < x.count; ++i)
        if(x.properties[p].is_list)
          EXPECT_EQ(std::vector<unsigned char>(x.data.begin() + std::ptrdiff_t(x.offset(i, p)),
                                               x.data.begin() + std::ptrdiff_t(x.offset(i + 1, 0))),
                    std::vector<unsigned char>(y.data.begin() + std::ptrdiff_t(y.offset(i, p)),
                                               y.data.begin() + std::ptrdiff_t(y.offset(i + 1, 0))))
            << x.name << " " << i << " " << name;
        else
          EXPECT_EQ(x.value(i, p), y.value(i, p)) << x.name << " " << i << " " << name;
    }
  }
}

TEST_F(File_attributes, PlyKeepsEveryElementAndPropertyInEachEncoding)
{
  write("in_ascii.ply", attributed_ply());
  const fpsmooth::Ply_file ascii = fpsmooth::read_ply_file(path("in_ascii.ply"));
  ASSERT_TRUE(fpsmooth::write_ply_file(ascii, fpsmooth::Ply_encoding::binary_little_endian, path("in_le.ply")));
  ASSERT_TRUE(fpsmooth::write_ply_file(ascii, fpsmooth::Ply_encoding::binary_big_endian, path("in_be.ply")));
  std::vector<std::vector<std::array<double, 3>>> results;
  for(const std::string name : {"ascii", "le", "be"})
  {
    ASSERT_EQ(smooth("in_" + name + ".ply", "out_" + name + ".ply"), 0) << slurp(path("stderr.txt"));
    const fpsmooth::Ply_file in = fpsmooth::read_ply_file(path("in_" + name + ".ply"));
    const fpsmooth::Ply_file out = fpsmooth::read_ply_file(path("out_" + name + ".ply"));
    EXPECT_EQ(out.encoding, in.encoding) << name;
    expect_same_except_vertices(in, out);
    const auto before = fpsmooth::ply_positions(in), after = fpsmooth::ply_positions(out);
    std::size_t moved = 0;
    for(std::size_t v = 0; v < before.size(); ++v)
      moved += before[v] != after[v];
    EXPECT_GT(moved, before.size() / 2) << name;
    // the normals are those of the smoothed surface: unit, and no longer all (0, 0, 1)
    const auto& vertices = out.elements[out.vertex_element];
    std::size_t turned = 0;
    for(std::size_t v = 0; v < vertices.count; ++v)
    {
      const double n[3] = {vertices.value(v, 3), vertices.value(v, 4), vertices.value(v, 5)};
      EXPECT_NEAR(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]), 1.0, 1e-6);
      turned += n[2] < 0.9;
    }
    EXPECT_GT(turned, vertices.count / 2) << name;
    results.push_back(after);
    if(name != "ascii") // the same layout: the same size
    {
      EXPECT_EQ(slurp(path("in_" + name + ".ply")).size(), slurp(path("out_" + name + ".ply")).size());
    }
  }
  EXPECT_EQ(results[0], results[1]);
  EXPECT_EQ(results[1], results[2]);
}

// Without vertex normals the writer reads nothing of the file's faces but the PLY's own
// face element (the tool frees the faces it read before smoothing): the faces, their
// properties and every other element come back as they were.
TEST_F(File_attributes, PlyWithoutNormalsKeepsItsFacesAndProperties)
{
  write("in.ply", attributed_ply(false));
  ASSERT_EQ(smooth("in.ply", "out.ply"), 0) << slurp(path("stderr.txt"));
  const fpsmooth::Ply_file in = fpsmooth::read_ply_file(path("in.ply"));
  const fpsmooth::Ply_file out = fpsmooth::read_ply_file(path("out.ply"));
  EXPECT_FALSE(fpsmooth::has_ply_vertex_normals(in));
  expect_same_except_vertices(in, out);
  EXPECT_NE(fpsmooth::ply_positions(in), fpsmooth::ply_positions(out));
}

// A clean triangle file goes through the flat path, where the working copy holds the
// file's points and the smoothing releases its triangles: an unused vertex keeps its
// position bit for bit, the faces come back as written and the vertex normals are those
// of the smoothed faces.
TEST_F(File_attributes, CleanTriangleFileKeepsAnUnusedVertexAndGetsNormalsOfTheSmoothedFaces)
{
  std::vector<std::array<double, 3>> points;
  fpsmooth::Polygons faces;
  noisy_cube(5, points, faces);
  points.push_back({{0.123456789012345, 9.87654321, -3.5}});
  std::ostringstream ply;
  ply.precision(17);
  ply << "ply\nformat ascii 1.0\nelement vertex " << points.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty double nx\nproperty double ny\n"
      << "property double nz\nelement face " << faces.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for(const auto& p : points)
    ply << p[0] << " " << p[1] << " " << p[2] << " 0 0 1\n";
  for(const auto f : faces)
    ply << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  write("in.ply", ply.str());
  const auto [in, out] = smooth_keeping_faces_and_unused_vertex("in.ply", "out.ply");
  ASSERT_EQ(out.points.size(), in.points.size());
  EXPECT_NE(out.points[0], in.points[0]);
  // the normal written at vertex 0: the unit area-weighted normal of its smoothed faces
  const fpsmooth::Ply_element& vertices = out.ply->elements[out.ply->vertex_element];
  fpsmooth::Vector expected = CGAL::NULL_VECTOR;
  for(const fpsmooth::Face_span f : out.polygons)
    if(std::find(f.begin(), f.end(), 0u) != f.end())
      expected = expected + CGAL::cross_product(out.points[f[1]] - out.points[f[0]], out.points[f[2]] - out.points[f[0]]);
  expected = expected / std::sqrt(expected.squared_length());
  const fpsmooth::Vector written(vertices.value(0, vertices.find("nx")), vertices.value(0, vertices.find("ny")),
                                 vertices.value(0, vertices.find("nz")));
  EXPECT_NEAR(std::sqrt((written - expected).squared_length()), 0.0, 1e-12);
  EXPECT_EQ(vertices.value(points.size() - 1, vertices.find("nz")), 0.0); // no face: no normal
}

TEST_F(File_attributes, NonManifoldInputKeepsItsVerticesAndFaces)
{
  // the noisy cube with a fin on an edge (a non-manifold edge), a triangle touching one
  // corner only (a non-manifold vertex), a duplicate point and an unused one
  std::vector<std::array<double, 3>> points;
  fpsmooth::Polygons faces;
  noisy_cube(5, points, faces);
  const std::size_t n = points.size();
  points.push_back({{3, 3, 3}});
  points.push_back({{4, 3, 3}});
  points.push_back({{0.3, 0.4, 5}});
  points.push_back(points[0]);
  points.push_back({{9, 9, 9}});
  faces.push_back({0, n, n + 1});                      // touches vertex 0 only
  faces.push_back({faces[0][0], faces[0][1], n + 2});  // a third face on the first edge
  faces.push_back({n + 3, faces[5][1], faces[5][2]});  // through the copy of vertex 0
  std::ostringstream off;
  off.precision(17);
  off << "OFF\n" << points.size() << " " << faces.size() << " 0\n";
  for(const auto& p : points)
    off << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& f : faces)
    off << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  write("in.off", off.str());
  const auto [in, out] = smooth_keeping_faces_and_unused_vertex("in.off", "out.off");
  ASSERT_EQ(out.points.size(), in.points.size());
  EXPECT_EQ(out.points[0], out.points[n + 3]); // the coincident points move together
  EXPECT_NE(out.points[0], in.points[0]);
  EXPECT_NE(slurp(path("stderr.txt")).find("the output keeps the file's vertices and faces"), std::string::npos);
}

TEST_F(File_attributes, PolygonsComeBackAsPolygons)
{
  const Quad_plane plane = bent_quad_plane(12, 3);
  std::ostringstream obj;
  obj.precision(17);
  for(const auto& p : plane.points)
    obj << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& q : plane.quads)
    obj << "f " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  write("quads.obj", obj.str());
  ASSERT_EQ(smooth("quads.obj", "out.obj"), 0) << slurp(path("stderr.txt"));
  const fpsmooth::Mesh_file in = fpsmooth::read_mesh_file(path("quads.obj"));
  const fpsmooth::Mesh_file out = fpsmooth::read_mesh_file(path("out.obj"));
  EXPECT_EQ(out.polygons, in.polygons);
  EXPECT_NE(out.points, in.points);
  ASSERT_EQ(smooth("quads.obj", "triangles.obj", "--triangulate"), 0);
  const fpsmooth::Mesh_file triangles = fpsmooth::read_mesh_file(path("triangles.obj"));
  EXPECT_EQ(triangles.polygons.size(), 2 * in.polygons.size());
  for(const auto& t : triangles.polygons)
    EXPECT_EQ(t.size(), 3u);
  EXPECT_EQ(triangles.points, out.points);
}

TEST_F(File_attributes, TriangulatedPlyFacesKeepTheirPolygonsProperties)
{
  write("quads.ply", "ply\nformat ascii 1.0\nelement vertex 6\nproperty double x\nproperty double y\n"
                     "property double z\nelement face 2\nproperty uchar red\nproperty list uchar int vertex_indices\n"
                     "property float weight\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 1 0.1\n"
                     "10 4 0 1 2 3 0.5\n20 4 1 4 5 2 0.25\n");
  ASSERT_EQ(smooth("quads.ply", "triangles.ply", "--triangulate"), 0) << slurp(path("stderr.txt"));
  const fpsmooth::Ply_file out = fpsmooth::read_ply_file(path("triangles.ply"));
  const auto& faces = out.elements[out.face_element];
  ASSERT_EQ(faces.count, 4u);
  const auto triangles = fpsmooth::ply_faces(out);
  for(std::size_t f = 0; f < 4; ++f)
  {
    EXPECT_EQ(triangles[f].size(), 3u);
    const bool first = faces.value(f, 0) == 10;
    EXPECT_EQ(faces.value(f, 2), first ? 0.5 : 0.25);
    for(std::size_t v : triangles[f]) // each triangle lies in the quad whose colour it has
      EXPECT_TRUE(first ? (v <= 3) : (v == 1 || v == 2 || v == 4 || v == 5)) << f << " " << v;
  }
  EXPECT_NE(slurp(path("triangles.ply")).find("element face 4\n"), std::string::npos);
}

// The lines of `text`.
std::vector<std::string> lines_of(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  for(std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

TEST_F(File_attributes, ObjKeepsEveryLineButTheNumbersOfItsVertices)
{
  // a noisy bent plane of quads with texture coordinates, a normal per vertex, vertex
  // colours, materials, objects, groups, smoothing groups and comments
  const int n = 10;
  const Quad_plane plane = bent_quad_plane(n, 5);
  std::ostringstream obj;
  obj.precision(17);
  obj << "# scanned\r\nmtllib scan.mtl\no scan\n";
  for(std::size_t v = 0; v < plane.points.size(); ++v)
    obj << "v " << plane.points[v][0] << " " << plane.points[v][1] << " " << plane.points[v][2] << " 0.5 0.25 "
        << double(v) / 128.0 << "\n";
  for(std::size_t v = 0; v < plane.points.size(); ++v)
    obj << "vt " << plane.points[v][0] / n << " " << plane.points[v][1] / n << "\nvn 0 0 1\n";
  obj << "g left\nusemtl skin\ns 1\n";
  for(std::size_t q = 0; q < plane.quads.size(); ++q)
  {
    if(q == plane.quads.size() / 2)
      obj << "g right\nusemtl cloth\ns off\n";
    obj << "f";
    for(int c : plane.quads[q])
      obj << " " << c << "/" << c << "/" << c;
    obj << "\n";
  }
  obj << "# end\n";
  write("in.obj", obj.str());
  ASSERT_EQ(smooth("in.obj", "out.obj"), 0) << slurp(path("stderr.txt"));
  const auto in = lines_of(slurp(path("in.obj"))), out = lines_of(slurp(path("out.obj")));
  ASSERT_EQ(in.size(), out.size());
  std::size_t moved = 0, normals = 0;
  for(std::size_t l = 0; l < in.size(); ++l)
  {
    std::istringstream a(in[l]), b(out[l]);
    std::string keyword;
    a >> keyword;
    if(keyword != "v" && keyword != "vn")
    {
      EXPECT_EQ(out[l], in[l]) << l;
      continue;
    }
    std::vector<double> x, y;
    b >> keyword;
    for(double value; a >> value;)
      x.push_back(value);
    for(double value; b >> value;)
      y.push_back(value);
    ASSERT_EQ(x.size(), y.size()) << l;
    if(keyword == "v")
    {
      EXPECT_EQ(std::vector<double>(x.begin() + 3, x.end()), std::vector<double>(y.begin() + 3, y.end())) << l;
      moved += x[2] != y[2];
      continue;
    }
    EXPECT_NEAR(y[0] * y[0] + y[1] * y[1] + y[2] * y[2], 1.0, 1e-9) << l;
    normals += y[2] < 1 - 1e-6; // no longer (0, 0, 1): the plane is bent
  }
  EXPECT_GT(moved, std::size_t(n * n / 2));
  EXPECT_GT(normals, std::size_t(n * n / 2));
  // as triangles: each quad's line becomes two, made of its own v/vt/vn triples
  ASSERT_EQ(smooth("in.obj", "triangles.obj", "--triangulate"), 0) << slurp(path("stderr.txt"));
  const auto triangles = lines_of(slurp(path("triangles.obj")));
  EXPECT_EQ(triangles.size(), in.size() + std::size_t(n * n));
  std::size_t faces = 0;
  for(const std::string& line : triangles)
    if(line.rfind("f ", 0) == 0)
    {
      ++faces;
      std::istringstream words(line.substr(2));
      std::vector<std::string> corners;
      for(std::string c; words >> c;)
        corners.push_back(c);
      ASSERT_EQ(corners.size(), 3u) << line;
      for(const std::string& c : corners) // v, vt and vn are the same index here
        EXPECT_EQ(c, c.substr(0, c.find('/')) + "/" + c.substr(0, c.find('/')) + "/" + c.substr(0, c.find('/')));
    }
  EXPECT_EQ(faces, std::size_t(2 * n * n));
}

TEST_F(File_attributes, StlKeepsItsEncodingHeaderAttributesAndSolidName)
{
  std::vector<std::array<double, 3>> points;
  fpsmooth::Polygons triangles;
  noisy_cube(6, points, triangles);
  fpsmooth::Stl_file ascii = fpsmooth::make_stl_file(points, triangles);
  ascii.solid_lines = {"solid scanned part 7"};
  ASSERT_TRUE(fpsmooth::write_stl_file(ascii, points, path("ascii.stl")));
  fpsmooth::Stl_file binary = ascii;
  binary.binary = true;
  binary.header = std::string("made by a scanner, serial 12345") + std::string(49, ' ');
  for(std::size_t f = 0; f < triangles.size(); ++f)
    binary.attributes.push_back(std::uint16_t(f * 37 % 65536));
  ASSERT_TRUE(fpsmooth::write_stl_file(binary, points, path("binary.stl")));
  for(const std::string name : {"ascii", "binary"})
  {
    ASSERT_EQ(smooth(name + ".stl", "out_" + name + ".stl"), 0) << slurp(path("stderr.txt"));
    const fpsmooth::Stl_file in = fpsmooth::read_stl_file(path(name + ".stl"));
    const fpsmooth::Stl_file out = fpsmooth::read_stl_file(path("out_" + name + ".stl"));
    EXPECT_EQ(out.binary, in.binary);
    EXPECT_EQ(out.header, in.header);
    EXPECT_EQ(out.attributes, in.attributes);
    EXPECT_EQ(out.solid_lines, in.solid_lines);
    // the corners that were one point are one point still: the same welding, facet for facet
    EXPECT_EQ(out.facets, in.facets);
    ASSERT_EQ(out.points.size(), in.points.size());
    std::size_t moved = 0;
    for(std::size_t v = 0; v < in.points.size(); ++v)
      moved += in.points[v] != out.points[v];
    EXPECT_GT(moved, in.points.size() / 2) << name;
  }
  EXPECT_EQ(slurp(path("binary.stl")).size(), slurp(path("out_binary.stl")).size());
  EXPECT_EQ(slurp(path("out_ascii.stl")).rfind("solid scanned part 7\n", 0), 0u);
  EXPECT_NE(slurp(path("out_ascii.stl")).find("endsolid scanned part 7\n"), std::string::npos);
}

TEST_F(File_attributes, OffKeepsColoursNormalsTexturesAndComments)
{
  // an STCNOFF (texture coordinates, colour and normal per vertex) bent plane of quads with
  // face colours
  const int n = 10;
  const Quad_plane plane = bent_quad_plane(n, 11);
  std::ostringstream off;
  off.precision(17);
  off << "# a scan\nSTCNOFF\n" << plane.points.size() << " " << plane.quads.size() << " 0\n";
  for(std::size_t v = 0; v < plane.points.size(); ++v)
    off << plane.points[v][0] << " " << plane.points[v][1] << " " << plane.points[v][2] << " 0 0 1 " << v % 256
        << " 128 64 255 " << double(v) / 64 << " 0.5\n";
  for(std::size_t q = 0; q < plane.quads.size(); ++q)
  {
    off << "4";
    for(int c : plane.quads[q])
      off << " " << c - 1;
    off << " " << q % 256 << " 0 0 # quad " << q << "\n";
  }
  write("in.off", off.str());
  ASSERT_EQ(smooth("in.off", "out.off"), 0) << slurp(path("stderr.txt"));
  const auto in = lines_of(slurp(path("in.off"))), out = lines_of(slurp(path("out.off")));
  ASSERT_EQ(in.size(), out.size());
  const std::size_t first_vertex = 3, first_face = first_vertex + plane.points.size();
  std::size_t moved = 0, turned = 0;
  for(std::size_t l = 0; l < in.size(); ++l)
  {
    if(l < first_vertex || l >= first_face)
    {
      EXPECT_EQ(out[l], in[l]) << l;
      continue;
    }
    std::istringstream a(in[l]), b(out[l]);
    std::vector<double> x, y;
    for(double value; a >> value;)
      x.push_back(value);
    for(double value; b >> value;)
      y.push_back(value);
    ASSERT_EQ(y.size(), 12u) << out[l];
    EXPECT_EQ(std::vector<double>(x.begin() + 6, x.end()), std::vector<double>(y.begin() + 6, y.end())) << l;
    EXPECT_NEAR(y[3] * y[3] + y[4] * y[4] + y[5] * y[5], 1.0, 1e-9) << l;
    moved += x[2] != y[2];
    turned += y[5] < 1 - 1e-6;
  }
  EXPECT_GT(moved, plane.points.size() / 2);
  EXPECT_GT(turned, plane.points.size() / 2);
  // as triangles: each quad's line becomes two with the quad's colour, and the face count follows
  ASSERT_EQ(smooth("in.off", "triangles.off", "--triangulate"), 0) << slurp(path("stderr.txt"));
  const auto triangles = lines_of(slurp(path("triangles.off")));
  ASSERT_EQ(triangles.size(), in.size() + plane.quads.size());
  EXPECT_EQ(triangles[2], std::to_string(plane.points.size()) + " " + std::to_string(2 * plane.quads.size()) + " 0");
  for(std::size_t t = 0; t < 2 * plane.quads.size(); ++t)
  {
    const std::string& line = triangles[first_face + t];
    EXPECT_EQ(line.rfind("3 ", 0), 0u) << line;
    EXPECT_NE(line.find(" " + std::to_string((t / 2) % 256) + " 0 0 # quad " + std::to_string(t / 2)),
              std::string::npos) << line;
  }
}

TEST_F(File_attributes, PlyPropertiesSelectConstrainedVerticesAndSmoothedFaces)
{
  // the attributed cube with a vertex selection (x < 0.5) and a face selection (z > 0.5)
  write("in.ply", attributed_ply());
  fpsmooth::Ply_file file = fpsmooth::read_ply_file(path("in.ply"));
  const auto positions = fpsmooth::ply_positions(file);
  const auto faces = fpsmooth::ply_faces(file);
  fpsmooth::Ply_element& vertices = file.elements[file.vertex_element];
  fpsmooth::Ply_element& face_element = file.elements[file.face_element];
  // reuse two properties as the selections: alpha (vertex) and red (face)
  const std::size_t alpha = vertices.find("alpha"), red = face_element.find("red");
  for(std::size_t v = 0; v < vertices.count; ++v)
    vertices.set_value(v, alpha, positions[v][0] < 0.5 ? 1 : 0);
  std::vector<bool> chosen(faces.size());
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    chosen[f] = positions[faces[f][0]][2] > 0.5 && positions[faces[f][1]][2] > 0.5 && positions[faces[f][2]][2] > 0.5;
    face_element.set_value(f, red, chosen[f] ? 1 : 0);
  }
  ASSERT_TRUE(fpsmooth::write_ply_file(file, file.encoding, path("selected.ply")));
  ASSERT_EQ(smooth("selected.ply", "constrained.ply", "--constrained-vertices alpha"), 0) << slurp(path("stderr.txt"));
  const auto constrained = fpsmooth::ply_positions(fpsmooth::read_ply_file(path("constrained.ply")));
  std::size_t moved = 0;
  for(std::size_t v = 0; v < positions.size(); ++v)
    if(positions[v][0] < 0.5)
      EXPECT_EQ(constrained[v], positions[v]) << v;
    else
      moved += constrained[v] != positions[v];
  EXPECT_GT(moved, 0u);
  ASSERT_EQ(smooth("selected.ply", "part.ply", "--faces red"), 0) << slurp(path("stderr.txt"));
  const auto part = fpsmooth::ply_positions(fpsmooth::read_ply_file(path("part.ply")));
  std::vector<bool> in_chosen_face(positions.size(), false);
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(std::size_t v : faces[f])
      in_chosen_face[v] = in_chosen_face[v] || chosen[f];
  moved = 0;
  for(std::size_t v = 0; v < positions.size(); ++v)
    if(!in_chosen_face[v])
      EXPECT_EQ(part[v], positions[v]) << v;
    else
      moved += part[v] != positions[v];
  EXPECT_GT(moved, 0u);
  // what cannot be a selection is refused with the reason
  EXPECT_NE(smooth("selected.ply", "no.ply", "--faces absent"), 0);
  EXPECT_NE(slurp(path("stderr.txt")).find("has no scalar face property 'absent'"), std::string::npos);
  fpsmooth::write_mesh_atomically(fpsmooth::make_grid_cube(3), path("cube3.off"));
  EXPECT_NE(smooth("cube3.off", "no.off", "--constrained-vertices alpha"), 0);
  EXPECT_NE(slurp(path("stderr.txt")).find("the input is not a PLY file"), std::string::npos);
}

TEST_F(File_attributes, EncodingCanBeChosen)
{
  write("in.ply", attributed_ply());
  ASSERT_EQ(smooth("in.ply", "binary.ply", "--encoding binary"), 0) << slurp(path("stderr.txt"));
  ASSERT_EQ(smooth("binary.ply", "ascii.ply", "--encoding ascii --iterations 1 --displacement-bound 0"), 0);
  const fpsmooth::Ply_file binary = fpsmooth::read_ply_file(path("binary.ply"));
  const fpsmooth::Ply_file ascii = fpsmooth::read_ply_file(path("ascii.ply"));
  EXPECT_EQ(binary.encoding, fpsmooth::Ply_encoding::binary_little_endian);
  EXPECT_EQ(ascii.encoding, fpsmooth::Ply_encoding::ascii);
  expect_same_except_vertices(binary, ascii);
  EXPECT_EQ(fpsmooth::ply_positions(binary), fpsmooth::ply_positions(ascii)); // a zero bound moves nothing
  ASSERT_EQ(smooth("in.ply", "out.stl", "--encoding binary"), 0);
  EXPECT_TRUE(fpsmooth::read_stl_file(path("out.stl")).binary);
  EXPECT_NE(slurp(path("stderr.txt")).find("cannot hold the input's other attributes"), std::string::npos);
  EXPECT_NE(smooth("in.ply", "out.ply", "--encoding utf8"), 0);
}

// Four big-endian bytes of `bits`.
std::string big_endian_word(std::uint32_t bits)
{
  return {char(bits >> 24), char(bits >> 16), char(bits >> 8), char(bits)};
}
std::string big_endian_word(float value)
{
  std::uint32_t bits;
  std::memcpy(&bits, &value, 4);
  return big_endian_word(bits);
}

TEST_F(File_attributes, BinaryOffKeepsColours)
{
  std::vector<std::array<double, 3>> points;
  fpsmooth::Polygons triangles;
  noisy_cube(6, points, triangles);
  std::string off = "# binary\nCOFF BINARY\n" + big_endian_word(std::uint32_t(points.size())) +
                    big_endian_word(std::uint32_t(triangles.size())) + big_endian_word(std::uint32_t(0));
  for(std::size_t v = 0; v < points.size(); ++v)
  {
    for(double c : points[v])
      off += big_endian_word(float(c));
    for(float c : {float(v % 7) / 7, 0.5f, 0.25f, 1.0f})
      off += big_endian_word(c);
  }
  for(std::size_t f = 0; f < triangles.size(); ++f)
  {
    off += big_endian_word(std::uint32_t(3));
    for(std::size_t v : triangles[f])
      off += big_endian_word(std::uint32_t(v));
    off += big_endian_word(std::uint32_t(3));
    for(float c : {float(f % 5) / 5, 0.75f, 0.125f})
      off += big_endian_word(c);
  }
  write("in.off", off);
  ASSERT_EQ(smooth("in.off", "out.off"), 0) << slurp(path("stderr.txt"));
  const fpsmooth::Off_file in = fpsmooth::read_off_file(path("in.off"));
  const fpsmooth::Off_file out = fpsmooth::read_off_file(path("out.off"));
  EXPECT_TRUE(out.binary);
  EXPECT_EQ(out.binary_header, in.binary_header);
  EXPECT_EQ(out.face_bytes, in.face_bytes); // indices and face colours, byte for byte
  ASSERT_EQ(out.vertex_values.size(), in.vertex_values.size());
  std::size_t moved = 0;
  for(std::size_t k = 0; k < in.vertex_values.size(); ++k)
    if(k % 7 >= 3) // the colour floats
      EXPECT_EQ(out.vertex_values[k], in.vertex_values[k]) << k;
    else
      moved += out.vertex_values[k] != in.vertex_values[k];
  EXPECT_GT(moved, points.size());
  EXPECT_EQ(slurp(path("out.off")).size(), off.size());
}

} // namespace
