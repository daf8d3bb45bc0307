// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The reader (src/mesh_io.cpp) called directly: every guard of doc/robustness.md refuses
// its file with a File_error naming the file and the reason, repairs are reported, and
// every file of fuzz/corpus/ is read or refused cleanly. The flat soup check against
// CGAL's. (The tool's exit codes and messages: test_tool.cpp.)

#include "mesh_io.h"
#include "soup_check.h"
#include "temporary_folder.h"
#include "test_meshes.h"

#include <CGAL/Polygon_mesh_processing/feature_preserving_smoothing.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using fpsmooth::Mesh;
using test_meshes::Point;

namespace {

class Reading : public Temporary_folder_test
{
protected:
  // reads `name` from the test folder; `repairs` receives what was repaired, one line each
  Mesh read(const std::string& name, std::string* repairs = nullptr) const
  {
    fpsmooth::Read_options options;
    options.report_repair = [repairs](const std::string& what) {
      if(repairs)
        *repairs += what + "\n";
    };
    return fpsmooth::read_triangle_mesh(path(name), options);
  }

  // reading `name` must throw a File_error naming the file and `reason`, in one line
  void expect_refused(const std::string& name, const std::string& reason) const
  {
    try
    {
      read(name);
      ADD_FAILURE() << name << " was read";
    }
    catch(const fpsmooth::File_error& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find(name), std::string::npos) << what;
      EXPECT_NE(what.find(reason), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
  }
};
std::string big_endian(std::int32_t value)
{
  const auto u = std::uint32_t(value);
  return {char(u >> 24), char(u >> 16), char(u >> 8), char(u)};
}
std::string big_endian_float(float value)
{
  std::int32_t bits;
  std::memcpy(&bits, &value, 4);
  return big_endian(bits);
}
// a binary OFF triangle whose face claims `face_size` indices
std::string binary_off_triangle(std::int32_t vertices, std::int32_t faces, std::int32_t face_size)
{
  std::string s = "OFF BINARY\n" + big_endian(vertices) + big_endian(faces) + big_endian(0);
  for(float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
    s += big_endian_float(c);
  return s + big_endian(face_size) + big_endian(0) + big_endian(1) + big_endian(2) + big_endian(0);
}

} // namespace

TEST_F(Reading, EmptyFile)
{
  write("empty.off", "");
  expect_refused("empty.off", "is empty");
}
TEST_F(Reading, BinaryGarbage)
{
  write("garbage.off", std::string("\x01\x02\xff\xfe garbage \x00\x7f", 16));
  expect_refused("garbage.off", "malformed");
  write("garbage.stl", std::string("\x01\x02\xff\xfe garbage \x00\x7f", 16));
  expect_refused("garbage.stl", "is not an STL file");
}
TEST_F(Reading, TruncatedFile)
{
  write("truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n");
  expect_refused("truncated.off", "malformed or truncated");
  // a COFF file that ends early made CGAL read colours past the end (a fuzzer find)
  write("colors.off", "COFF\n2 2 0\n");
  expect_refused("colors.off", "promises 2 vertices and the file ends after 0");
  write("faces.off", "COFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_refused("faces.off", "promises 2 faces and the file ends after 1");
}
TEST_F(Reading, NanCoordinate)
{
  write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  expect_refused("nan.obj", "nan.obj: ");
}
TEST_F(Reading, InfiniteCoordinate)
{
  write("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1e999 0\n3 0 1 2\n");
  expect_refused("inf.off", "inf.off: ");
}
TEST_F(Reading, IndexOutOfRange)
{
  write("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  expect_refused("index.off", "index.off: ");
}
TEST_F(Reading, QuadFaceIsSmoothedOnItsTriangulation)
{
  write("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  EXPECT_EQ(read("quad.off").num_faces(), 2u);
}
TEST_F(Reading, NonManifoldEdgeIsRepairedAndSaidSo)
{
  write("fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  std::string repairs;
  EXPECT_EQ(read("fin.off", &repairs).num_faces(), 3u);
  EXPECT_NE(repairs.find("not a clean oriented manifold mesh, repaired"), std::string::npos) << repairs;
  EXPECT_NE(repairs.find("non-manifold vertex copies made (they move together)"), std::string::npos) << repairs;
}
TEST_F(Reading, NonManifoldVertexIsSplit)
{
  // a bow tie: two triangles sharing vertex 0 only
  write("bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n");
  std::string repairs;
  EXPECT_EQ(read("bowtie.off", &repairs).num_vertices(), 6u);
  EXPECT_NE(repairs.find("1 non-manifold vertex copy made"), std::string::npos) << repairs;
}
TEST_F(Reading, InconsistentOrientationIsRepaired)
{
  write("flip.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n");
  std::string repairs;
  read("flip.off", &repairs);
  EXPECT_NE(repairs.find("faces oriented consistently"), std::string::npos) << repairs;
}
TEST_F(Reading, UnrepairableInputIsRefused)
{
  write("degenerate.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n3 2 2 2\n");
  expect_refused("degenerate.off", "contains no face with three distinct vertices");
}
TEST_F(Reading, PolygonsAreTriangulated)
{
  write("quads.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0.2\nf 1 2 3 4\nf 2 5 6 3\n");
  std::string repairs;
  EXPECT_EQ(read("quads.obj", &repairs).num_faces(), 4u);
  EXPECT_NE(repairs.find("smoothed on a triangulation of its polygons: 2 faces became 4 triangles"), std::string::npos) << repairs;
  // a corner on a straight side (collinear with its neighbours) is still a simple polygon
  write("side.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 1 2 3 4 5\n");
  EXPECT_EQ(read("side.obj").num_faces(), 3u);
}
TEST_F(Reading, PolygonsThatCannotBeTriangulatedAreRefused)
{
  // reduced from fuzzer finds that CGAL's triangulate_faces does not survive: polygons
  // whose projection crosses itself, and a polygon with collinear corners (no area)
  write("crossing.obj", "v 1 1 1\nv 1 -1 -24\nv -1 1 1\nv -1 -1 1\nv 1 -1 -2\nv 1 -1 -24\n"
                        "f 1 2 3 4\nf 1 4 3 5 6\n");
  expect_refused("crossing.obj", "is not a simple polygon");
  write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 0 1 0\nf 1 2 3 4\nf 1 4 5\n");
  expect_refused("flat.obj", "is not a simple polygon (no area");
  // simple when seen along the y axis, crossing itself along its normal, as
  // triangulate_faces projects it (a campaign find: a null face in the triangulation)
  write("skew.obj", "v 1 1 1\nv -1 -1 1\nv 0 1 0\nv -3 3 -1\nv 1 -1 -1\nf 1 2 3 4 5\n");
  expect_refused("skew.obj", "face 0 is not a simple polygon");
}
TEST_F(Reading, ValidMeshKeepsCoincidentAndUnreferencedVertices)
{
  // vertex 4 sits on vertex 0 (a seam), vertex 5 is referenced by no face
  write("seam.off", "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 0\n9 9 9\n3 0 1 2\n3 2 1 4\n");
  std::string repairs;
  const Mesh mesh = read("seam.off", &repairs);
  EXPECT_EQ(repairs, "");
  EXPECT_EQ(mesh.num_vertices(), 6u);
  EXPECT_EQ(mesh.point(Mesh::Vertex_index(5)), Point(9, 9, 9));
}
TEST_F(Reading, MixedLineEndingsAreRead)
{
  write("crlf.off", "OFF\r\n3 1 0\r\n0 0 0\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n");
  EXPECT_NO_THROW(read("crlf.off"));
}
TEST_F(Reading, AbsurdCountsAreRefusedWithoutAllocating)
{
  // CGAL's OFF reader would allocate what these promise (10^9 faces: 23 GB)
  write("huge.off", "OFF\n1000000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_refused("huge.off", "more than a file of 48 bytes can hold");
  write("faces.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_refused("faces.off", "promises 3 vertices and 1000000000 faces");
  write("face_size.off", "OFF\n3 1 0\n0 0 0 # a comment\n\n1 0 0\n0 1 0\n1000000000 0 1 2\n");
  expect_refused("face_size.off", "OFF face 0 promises 1000000000 vertices and lists 3");
  write("negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n");
  expect_refused("negative.off", "negative.off: is malformed");
  write("huge.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_refused("huge.ply", "huge.ply: ");
  std::string stl(80, '\0');
  stl += std::string("\xff\xff\xff\x7f", 4) + std::string(50, '\0');
  write("huge.stl", stl);
  expect_refused("huge.stl", "huge.stl: ");
}

TEST_F(Reading, PlyListCountsPastTheEndAreRefusedWithoutAllocating)
{
  // one list claiming 4 x 10^9 entries made CGAL's reader fill 16 GB (a fuzzer find);
  // ours reads 32-bit counts and refuses one larger than what is left of the file
  write("uint.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n"
                    "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n");
  expect_refused("uint.ply", "face item 0 has a list of 4000000000 entries");
  write("uint_ok.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n"
                       "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(read("uint_ok.ply").num_faces(), 1u);
}
TEST_F(Reading, PlyElementOnTheFormatLineIsNoElement)
{
  // CGAL read the second line as the format ("element" "ascii" "1"), and the property
  // after it belonged to no element (CI's fuzz minute); the second line must be a format
  write("format.ply", "ply\nelement ascii 1\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 0\nproperty list uchar int vertex_indices\nend_header\n1 2 3\n");
  expect_refused("format.ply", "its PLY format line is 'element ascii 1'");
}
TEST_F(Reading, PlyHeaderEndsWithItsOwnLine)
{
  // the body of a file whose end_header line never ended started past the end of the
  // file (a fuzzer find on our reader: a read out of bounds)
  write("end.ply", std::string("ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty double x\n"
                               "property double y\nproperty double z\nelement face 0\n"
                               "property list uchar int vertex_indices\nend_header\t\xff\xff"));
  expect_refused("end.ply", "its PLY header ends with the line 'end_header");
}
TEST_F(Reading, PlyPropertiesOfUnknownTypeAreRefused)
{
  // CGAL drops such a property silently; an element left without properties then loops
  // over its count without reading (a fuzzer find)
  write("unknown.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nelement junk 9\nproperty doubl w\nelement face 1\n"
                       "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_refused("unknown.ply", "has the unknown type 'doubl'");
}
TEST_F(Reading, BinaryOffCountsAreChecked)
{
  write("ok.off", binary_off_triangle(3, 1, 3));
  EXPECT_EQ(read("ok.off").num_faces(), 1u);
  // a face promising 2 * 10^9 indices made CGAL's reader fill 16 GB; ours checks every
  // count against the bytes left before it reads
  write("face.off", binary_off_triangle(3, 1, 2000000000));
  expect_refused("face.off", "its binary OFF face size is 2000000000, more than the 16 bytes left can hold");
  write("vertices.off", binary_off_triangle(2000000000, 1, 3));
  expect_refused("vertices.off", "its binary OFF vertex count is 2000000000");
  write("short.off", binary_off_triangle(3, 1, 3).substr(0, 40));
  expect_refused("short.off", "its binary OFF vertex count is 3, more than the 25 bytes left can hold");
  write("short_face.off", binary_off_triangle(3, 1, 3).substr(0, 70));
  expect_refused("short_face.off", "its binary OFF face size is 3, more than the 7 bytes left can hold");
  // CGAL scanned keywords byte by byte, so "OFF\0BINARY" was a binary header to it (a
  // fuzzer find); to us a NUL is not a blank, and the header is no OFF keyword
  write("nul.off", std::string("OFF\0BINARY\0junk\n", 16) + big_endian(0x07070707) + big_endian(1) + big_endian(0));
  expect_refused("nul.off", "does not start with an OFF keyword");
  write("dimension.off", std::string("nOFF BINARY\n") + big_endian(3) + big_endian(3) + big_endian(1000000000) +
                           big_endian(0));
  expect_refused("dimension.off", "is an nOFF file");
}
TEST_F(Reading, OffRecordsAreChecked)
{
  // CGAL 5.5 read COFF colours and STOFF textures past the end of a short record
  // (fuzzer finds); our reader keeps what follows the coordinates as text, and checks
  // the numbers it reads
  const std::string faces = "3 0 1 2\n";
  write("colors.off", "COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0 0 255 0 255\n0 1 0 7\n" + faces);
  EXPECT_EQ(read("colors.off").num_faces(), 1u);
  write("two.off", "COFF\n3 1 0\n0 0 0 255 0\n1 0 0\n0 1 0\n" + faces);
  EXPECT_EQ(read("two.off").num_faces(), 1u);
  write("short.off", "COFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n" + faces);
  expect_refused("short.off", "line 3: a vertex has 2 numbers, fewer than its kind needs");
  write("normals.off", "NOFF\n3 1 0\n0 0 0 0 0\n1 0 0 0 0 1\n0 1 0 0 0 1\n" + faces);
  expect_refused("normals.off", "line 3: a vertex has 5 numbers, fewer than its kind needs");
  write("texture.off", "STOFF\n 5 0\n1\x07\x1f""char\x07\x07""3d\n");
  expect_refused("texture.off", "is malformed: line 3");
  // "0+1" is not a number to us (CGAL read it as two)
  write("counts.off", "OFF\n3 1+0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_refused("counts.off", "the count '1+0' is not a number");
  write("nan.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n");
  expect_refused("nan.off", "line 4: the coordinate 'x' is not a number");
  write("weight.off", "4OFF\n3 1 0\n0 0 0 1\n1 0 0 0\n0 1 0 1\n3 0 1 2\n");
  expect_refused("weight.off", "a 4OFF vertex has the weight 0");
  write("dimension.off", "nOFF\n3\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_refused("dimension.off", "is an nOFF file");
}
TEST_F(Reading, ObjIndicesNameWhatTheFileHas)
{
  // a face may come before its vertices (absolute indices); relative ones count back
  // from what was read before the face
  write("forward.obj", "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_EQ(read("forward.obj").num_faces(), 1u);
  write("relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n");
  EXPECT_EQ(read("relative.obj").num_faces(), 1u);
  write("before.obj", "f -1 -2 -3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
  expect_refused("before.obj", "line 1: the face corner '-1' has no vertex index");
  write("texture.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/2 2/1 3/1\n");
  expect_refused("texture.obj", "line 5: a face corner names a vertex, texture coordinate or normal the file does not "
                                "have (3 vertices, 1 texture coordinates, 0 normals)");
  write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  expect_refused("zero.obj", "has no vertex index");
}
TEST_F(Reading, HugeIndexIsRefused)
{
  write("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 123456789012345678\n");
  expect_refused("index.obj", "index.obj: ");
}

TEST(FaceList, HoldsTrianglesWithoutOffsetsAndFacesOfMixedDegreesWithThem)
{
  fpsmooth::Face_list faces{{0, 1, 2}, {2, 1, 3}};
  EXPECT_EQ(faces.uniform_degree(), 3u);
  faces.push_back({3, 1, 4, 5});
  EXPECT_EQ(faces.uniform_degree(), 0u);
  const std::vector<std::vector<std::size_t>> expected = {{0, 1, 2}, {2, 1, 3}, {3, 1, 4, 5}};
  ASSERT_EQ(faces.size(), expected.size());
  for(std::size_t f = 0; f < expected.size(); ++f)
  {
    EXPECT_EQ(faces[f].size(), expected[f].size());
    EXPECT_EQ(faces[f].to_vector(), expected[f]);
  }
  EXPECT_EQ(faces.to_vectors(), expected);
  EXPECT_EQ(fpsmooth::Face_list(expected), faces);
  EXPECT_NE(fpsmooth::Face_list({{0, 1, 2}, {2, 1, 3}}), faces);
  std::size_t corners = 0;
  for(const fpsmooth::Face_span face : faces)
    corners += face.size();
  EXPECT_EQ(corners, 10u);
}

TEST(FaceList, RefusesVertexNumbersPast32Bits)
{
  fpsmooth::Face_list faces;
  EXPECT_THROW(faces.push_back({0, 1, std::size_t(1) << 32}), std::length_error);
  faces.push_back({0, 1, (std::size_t(1) << 32) - 1});
  EXPECT_EQ(faces[0][2], (std::size_t(1) << 32) - 1);
}

TEST(SoupCheck, AgreesWithCgalOnRandomAndStructuredSoups)
{
  // the flat check must answer as PMP::is_polygon_soup_a_polygon_mesh() does, or
  // polygon_soup_to_polygon_mesh() would be fed a soup it cannot build
  using Polygons = std::vector<std::vector<std::size_t>>;
  std::mt19937 engine(5);
  std::size_t meshes = 0;
  const auto expect_agreement = [&](const Polygons& polygons, std::size_t points) {
    const bool cgal = CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons);
    EXPECT_EQ(fpsmooth::is_polygon_soup_a_polygon_mesh(polygons, points), cgal);
    EXPECT_EQ(fpsmooth::is_polygon_soup_a_polygon_mesh(fpsmooth::Face_list(polygons), points), cgal);
    meshes += cgal ? 1 : 0;
  };
  // pieces of an octahedron (a closed manifold), possibly flipped, doubled or glued at a vertex
  const Polygons octahedron = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for(int trial = 0; trial < 4000; ++trial)
  {
    Polygons soup;
    for(const auto& f : octahedron)
      if(engine() % 4 != 0 || trial % 2 == 0)
        soup.push_back(f);
    if(engine() % 3 == 0 && !soup.empty())
    {
      auto& flipped = soup[engine() % soup.size()];
      std::reverse(flipped.begin(), flipped.end());
    }
    if(engine() % 4 == 0 && !soup.empty())
    {
      const std::vector<std::size_t> doubled = soup[engine() % soup.size()];
      soup.push_back(doubled);
    }
    if(engine() % 4 == 0) // a second octahedron sharing vertex 4 (a bowtie) or not
    {
      const std::size_t shift = engine() % 2 == 0 ? 5 : 6;
      for(const auto& f : octahedron)
      {
        std::vector<std::size_t> g;
        for(std::size_t v : f)
          g.push_back(v == 4 && shift == 5 ? 4 : v + 6);
        soup.push_back(g);
      }
    }
    if(engine() % 5 == 0) // a random polygon, maybe a quad, maybe with a repeated vertex
    {
      std::vector<std::size_t> g(3 + engine() % 2);
      for(auto& v : g)
        v = engine() % 12;
      soup.push_back(g);
    }
    expect_agreement(soup, 12);
  }
  EXPECT_GT(meshes, 500u); // both answers occur often
  // a fan of 200 triangles around vertex 0 (the sorted path of the check), then cut open
  Polygons fan;
  for(std::size_t k = 0; k < 200; ++k)
    fan.push_back({0, 1 + k, 1 + (k + 1) % 200});
  expect_agreement(fan, 201);
  fan.erase(fan.begin() + 50);
  expect_agreement(fan, 201);
  fan.erase(fan.begin() + 120);
  expect_agreement(fan, 201);
}

// Every input the fuzzer kept (fuzz/corpus/: its seeds and a file for each cause it
// found, named after it) goes through what fuzz/fuzz_read_smooth.cpp does with it: the
// first byte picks the format, the rest is the file; what is read is
// smoothed. Each must be read into finite positions or refused with a File_error naming
// the file, never crash or throw anything else (the sanitizers run the same in CI).
class Fuzz_corpus : public ::testing::TestWithParam<std::string>
{};

std::vector<std::string> corpus_files()
{
  std::vector<std::string> files;
  for(const auto& entry : fs::directory_iterator(FPSMOOTH_FUZZ_CORPUS))
    if(entry.is_regular_file())
      files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

TEST_P(Fuzz_corpus, IsReadOrRefusedCleanly)
{
  std::ifstream in(std::string(FPSMOOTH_FUZZ_CORPUS) + "/" + GetParam(), std::ios::binary);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(data.empty());
  static const char* const extensions[] = {".off", ".obj", ".ply", ".stl"};
  const unsigned char selector = static_cast<unsigned char>(data[0]);
  const fs::path file = fs::temp_directory_path() / ("fpsmooth_corpus_" + std::to_string(::getpid()) + "_" +
                                                     GetParam() + extensions[selector % 4]);
  std::ofstream(file, std::ios::binary) << data.substr(1);
  try
  {
    Mesh mesh = fpsmooth::read_triangle_mesh(file.string());
    EXPECT_TRUE(mesh.is_valid(false));
    CGAL::Polygon_mesh_processing::feature_preserving_smoothing(mesh, CGAL::parameters::number_of_iterations(3));
    for(auto v : mesh.vertices())
      for(int k = 0; k < 3; ++k)
        EXPECT_TRUE(std::isfinite(mesh.point(v)[k]));
  }
  catch(const fpsmooth::File_error& e)
  {
    EXPECT_NE(std::string(e.what()).find(file.filename().string()), std::string::npos) << e.what();
  }
  fs::remove(file);
}

INSTANTIATE_TEST_SUITE_P(Corpus, Fuzz_corpus, ::testing::ValuesIn(corpus_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for(char& c : name)
                             if(!std::isalnum(static_cast<unsigned char>(c)))
                               c = '_';
                           return name;
                         });
