// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The compare metrics against hand cases, and the fpsmooth binary end to end: every
// error path (exit code, message, no output file) and the happy paths.

#include "demo_cube.h"
#include "mesh_io.h"
#include "metrics.h"
#include "soup_check.h"
#include "test_meshes.h"

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <random>
#include <string>

#include <csignal>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using fpsmooth::Mesh;
using test_meshes::Point;

namespace {

Mesh square_with_raised_corner(double h)
{
  return test_meshes::to_mesh<Mesh>({{{0, 0, 0}, {1, 0, 0}, {1, 1, h}, {0, 1, 0}}, {{0, 1, 3}, {1, 2, 3}}});
}

} // namespace

TEST(CompareMetrics, IdenticalMeshesHaveZeroError)
{
  const Mesh cube = fpsmooth::make_grid_cube(3);
  const auto c = fpsmooth::compare_meshes(cube, cube);
  EXPECT_EQ(c.mean_normal_angle_degrees, 0.0);
  EXPECT_EQ(c.ev, 0.0);
  EXPECT_EQ(c.hausdorff_per_diagonal, 0.0);
  ASSERT_TRUE(c.volume_change.has_value());
  EXPECT_EQ(*c.volume_change, 0.0);
  EXPECT_EQ(c.faces_compared, cube.num_faces());
}

TEST(CompareMetrics, RaisedCornerByHand)
{
  const double h = 0.1;
  const Mesh reference = square_with_raised_corner(0.0);
  const Mesh result = square_with_raised_corner(h);
  const auto c = fpsmooth::compare_meshes(reference, result);
  // face 0 is unchanged; face 1 = (1,0,0) (1,1,h) (0,1,0) has normal (-h, -h, 1)/|.|
  const double tilt = std::acos(1.0 / std::sqrt(1 + 2 * h * h)) * 180 / CGAL_PI;
  EXPECT_NEAR(c.mean_normal_angle_degrees, tilt / 2, 1e-9);
  // only the raised vertex is off the reference, by h; its area is a third of face 1's
  const double area0 = 0.5, area1 = 0.5 * std::sqrt(1 + 2 * h * h);
  const double raised_area = area1 / 3, total_area = area0 + area1;
  EXPECT_NEAR(c.ev, std::sqrt(raised_area * h * h / total_area), 1e-12);
  const double mean_edge = (4 + std::sqrt(2.0)) / 5;
  EXPECT_NEAR(c.ev_per_edge, c.ev / mean_edge, 1e-12);
  EXPECT_NEAR(c.hausdorff_per_diagonal, h / std::sqrt(2.0), 1e-12);
  EXPECT_FALSE(c.volume_change.has_value()); // open
}

TEST(CompareMetrics, ScaledCubeChangesVolumeNotNormals)
{
  const Mesh cube = fpsmooth::make_grid_cube(2);
  Mesh larger = cube;
  for(auto v : larger.vertices())
    larger.point(v) = CGAL::ORIGIN + 1.1 * (larger.point(v) - CGAL::ORIGIN);
  const auto c = fpsmooth::compare_meshes(cube, larger);
  EXPECT_NEAR(c.mean_normal_angle_degrees, 0.0, 1e-6);
  EXPECT_NEAR(*c.volume_change, 1.1 * 1.1 * 1.1 - 1, 1e-12);
}

TEST(CompareMetrics, DifferentFaceCountsAreRefused)
{
  EXPECT_THROW(fpsmooth::compare_meshes(fpsmooth::make_grid_cube(2), fpsmooth::make_grid_cube(3)),
               std::invalid_argument);
}

// ---------------------------------------------------------------------------------
namespace {

struct Tool_run
{
  int code;
  std::string out, err;
};

class Tool : public ::testing::Test
{
protected:
  fs::path dir;

  void SetUp() override
  {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::temp_directory_path() / (std::string("fpsmooth_test_") + info->name() + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    fpsmooth::write_mesh_atomically(fpsmooth::make_grid_cube(4), path("cube.off"));
  }
  void TearDown() override { fs::remove_all(dir); }

  std::string path(const std::string& name) const { return (dir / name).string(); }

  void write(const std::string& name, const std::string& text) const { std::ofstream(path(name)) << text; }

  static std::string slurp(const std::string& file)
  {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  Tool_run run(const std::string& args) const
  {
    const std::string out = path("stdout.txt"), err = path("stderr.txt");
    const int status = std::system((std::string(FPSMOOTH_BINARY) + " " + args + " >" + out + " 2>" + err).c_str());
    Tool_run r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
    fs::remove(out);
    fs::remove(err);
    return r;
  }

  // the files in the test folder besides the given ones
  std::size_t file_count() const
  {
    return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }

  // smoothing `input` must fail with `code`, name `named` and the reason, and create nothing
  void expect_refused(const std::string& input, const std::string& reason, int code = 2,
                      const std::string& extra = "")
  {
    const std::size_t before = file_count();
    const Tool_run r = run("smooth " + path(input) + " " + path("out.off") + " " + extra);
    EXPECT_EQ(r.code, code) << r.err;
    EXPECT_NE(r.err.find(input), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(path("out.off")));
    EXPECT_EQ(file_count(), before);
  }

  // the command must fail with exit code 2, say why in one line and create nothing
  void expect_refused_with_args(const std::string& args, const std::string& reason)
  {
    const std::size_t before = file_count();
    const Tool_run r = run(args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(file_count(), before);
  }
};

} // namespace

TEST_F(Tool, MissingFile) { expect_refused("absent.off", "no such file"); }
TEST_F(Tool, FolderAsInput)
{
  fs::create_directories(path("folder.off"));
  expect_refused("folder.off", "is a folder");
}
TEST_F(Tool, EmptyFile)
{
  write("empty.off", "");
  expect_refused("empty.off", "is empty");
}
TEST_F(Tool, BinaryGarbage)
{
  write("garbage.off", std::string("\x01\x02\xff\xfe garbage \x00\x7f", 16));
  expect_refused("garbage.off", "malformed");
}
TEST_F(Tool, TruncatedFile)
{
  write("truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n");
  expect_refused("truncated.off", "malformed or truncated");
  // a COFF file that ends early made CGAL read colours past the end (a fuzzer find)
  write("colors.off", "COFF!2 2 0\n");
  expect_refused("colors.off", "promises 2 vertices and the file ends after 0");
  write("faces.off", "COFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_refused("faces.off", "promises 2 faces and the file ends after 1");
}
TEST_F(Tool, NanCoordinate)
{
  write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  expect_refused("nan.obj", "nan.obj: ");
}
TEST_F(Tool, InfiniteCoordinate)
{
  write("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1e999 0\n3 0 1 2\n");
  expect_refused("inf.off", "inf.off: ");
}
TEST_F(Tool, IndexOutOfRange)
{
  write("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  expect_refused("index.off", "index.off: ");
}
TEST_F(Tool, QuadFace)
{
  write("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  expect_refused("quad.off", "only triangle meshes");
}
TEST_F(Tool, NonManifoldEdgeIsRepairedAndSaidSo)
{
  write("fin.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  const Tool_run r = run("smooth " + path("fin.off") + " " + path("out.off"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("fin.off: not a clean oriented manifold mesh, repaired"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("points added to split non-manifold vertices"), std::string::npos) << r.err;
  EXPECT_EQ(fpsmooth::read_triangle_mesh(path("out.off")).num_faces(), 3u);
}
TEST_F(Tool, NonManifoldVertexIsSplit)
{
  // a bow tie: two triangles sharing vertex 0 only
  write("bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n");
  const Tool_run r = run("smooth " + path("bowtie.off") + " " + path("out.off"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("1 point added to split non-manifold vertices"), std::string::npos) << r.err;
  EXPECT_EQ(fpsmooth::read_triangle_mesh(path("out.off")).num_vertices(), 6u);
}
TEST_F(Tool, InconsistentOrientationIsRepaired)
{
  write("flip.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n");
  const Tool_run r = run("smooth " + path("flip.off") + " " + path("out.off"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("faces oriented consistently"), std::string::npos) << r.err;
}
TEST_F(Tool, UnrepairableInputIsRefused)
{
  write("degenerate.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n3 2 2 2\n");
  expect_refused("degenerate.off", "could not be repaired");
}
TEST_F(Tool, PolygonsAreTriangulatedOnRequest)
{
  write("quads.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0.2\nf 1 2 3 4\nf 2 5 6 3\n");
  const Tool_run r = run("smooth " + path("quads.obj") + " " + path("out.off") + " --triangulate");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("triangulated its polygons: 2 faces became 4 triangles"), std::string::npos) << r.err;
  EXPECT_EQ(fpsmooth::read_triangle_mesh(path("out.off")).num_faces(), 4u);
  fs::remove(path("out.off"));
  // a corner on a straight side (collinear with its neighbours) is still a simple polygon
  write("side.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nf 1 2 3 4 5\n");
  EXPECT_EQ(run("smooth " + path("side.obj") + " " + path("out.off") + " --triangulate --quiet").code, 0);
  EXPECT_EQ(fpsmooth::read_triangle_mesh(path("out.off")).num_faces(), 3u);
}
TEST_F(Tool, PolygonsThatCannotBeTriangulatedAreRefused)
{
  // reduced from fuzzer finds that CGAL's triangulate_faces does not survive: polygons
  // whose projection crosses itself, and a polygon with collinear corners (no area)
  write("crossing.obj", "v 1 1 1\nv 1 -1 -24\nv -1 1 1\nv -1 -1 1\nv 1 -1 -2\nv 1 -1 -24\n"
                        "f 1 2 3 4\nf 1 4 3 5 6\n");
  expect_refused("crossing.obj", "is not a simple polygon", 2, "--triangulate");
  write("flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 0 1 0\nf 1 2 3 4\nf 1 4 5\n");
  expect_refused("flat.obj", "is not a simple polygon (no area", 2, "--triangulate");
  // simple when seen along the y axis, crossing itself along its normal, as
  // triangulate_faces projects it (a campaign find: a null face in the triangulation)
  write("skew.obj", "v 1 1 1\nv -1 -1 1\nv 0 1 0\nv -3 3 -1\nv 1 -1 -1\nf 1 2 3 4 5\n");
  expect_refused("skew.obj", "face 0 is not a simple polygon", 2, "--triangulate");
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
TEST_F(Tool, ValidMeshKeepsCoincidentAndUnreferencedVertices)
{
  // vertex 4 sits on vertex 0 (a seam), vertex 5 is referenced by no face
  write("seam.off", "OFF\n6 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 0\n9 9 9\n3 0 1 2\n3 2 1 4\n");
  const Tool_run r = run("smooth " + path("seam.off") + " " + path("out.off"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("repaired"), std::string::npos) << r.err;
  const Mesh out = fpsmooth::read_triangle_mesh(path("out.off"));
  EXPECT_EQ(out.num_vertices(), 6u);
  EXPECT_EQ(out.point(Mesh::Vertex_index(5)), Point(9, 9, 9));
}
TEST_F(Tool, MixedLineEndingsAreRead)
{
  write("crlf.off", "OFF\r\n3 1 0\r\n0 0 0\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n");
  EXPECT_EQ(run("smooth " + path("crlf.off") + " " + path("out.off") + " --quiet").code, 0);
}
TEST_F(Tool, AbsurdCountsAreRefusedWithoutAllocating)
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
namespace {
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

TEST_F(Tool, PlyListsWith32BitCountsAreRefused)
{
  // one list claiming 4 x 10^9 entries made CGAL's reader fill 16 GB (a fuzzer find)
  write("uint.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n"
                    "0 0 0\n1 0 0\n0 1 0\n4000000000 0 1 2\n");
  expect_refused("uint.ply", "with a count of type 'uint'");
}
TEST_F(Tool, PlyPropertiesOfUnknownTypeAreRefused)
{
  // CGAL drops such a property silently; an element left without properties then loops
  // over its count without reading (a fuzzer find)
  write("unknown.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nelement junk 9\nproperty doubl w\nelement face 1\n"
                       "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_refused("unknown.ply", "has the unknown type 'doubl'");
}
TEST_F(Tool, BinaryOffCountsAreChecked)
{
  write("ok.off", binary_off_triangle(3, 1, 3));
  EXPECT_EQ(run("smooth " + path("ok.off") + " " + path("out.off") + " --quiet").code, 0);
  fs::remove(path("out.off"));
  // a face promising 2 * 10^9 indices made CGAL's reader fill 16 GB
  write("face.off", binary_off_triangle(3, 1, 2000000000));
  expect_refused("face.off", "binary OFF face 0 promises 2000000000 vertices");
  write("vertices.off", binary_off_triangle(2000000000, 1, 3));
  expect_refused("vertices.off", "promises 2000000000 vertices and 1 faces");
  // CGAL scans keywords byte by byte: a NUL ends "OFF" and "BINARY" as a space would, and
  // the rest of the BINARY line is skipped (a fuzzer find: 117 million vertices, 2.8 GB)
  write("nul.off", std::string("OFF\0BINARY\0junk\n", 16) + big_endian(0x07070707) + big_endian(1) + big_endian(0));
  expect_refused("nul.off", "promises 117901063 vertices and 1 faces");
  write("nul_ok.off", std::string("OFF\0BINARY\0junk\n", 16) + binary_off_triangle(3, 1, 3).substr(11));
  EXPECT_EQ(run("smooth " + path("nul_ok.off") + " " + path("out.off") + " --quiet").code, 0);
  fs::remove(path("out.off"));
  // the dimension of an nOFF header comes before the counts
  write("dimension.off", "nOFF\n3\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  expect_refused("dimension.off", "promises 3 vertices and 1000000000 faces");
}
TEST_F(Tool, OffColoursAndTexturesAreChecked)
{
  // CGAL 5.5 reads COFF colours and STOFF textures past the end of a short record (fuzzer finds)
  const std::string faces = "3 0 1 2\n";
  write("colors.off", "COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0 0 255 0 255\n0 1 0 7\n" + faces);
  EXPECT_EQ(run("smooth " + path("colors.off") + " " + path("out.off") + " --quiet").code, 0);
  fs::remove(path("out.off"));
  write("two.off", "COFF\n3 1 0\n0 0 0 255 0\n1 0 0\n0 1 0\n" + faces);
  expect_refused("two.off", "OFF vertex 0 has 2 colour components");
  write("short.off", "COFF\n3 1 0\n0 0\n1 0 0\n0 1 0\n" + faces);
  expect_refused("short.off", "OFF vertex 0 has 2 numbers, fewer than its header promises");
  write("later.off", "COFF\n3 1 0\n0 0 0 1 1 1\n1 0 0\n0 1 0\n" + faces);
  expect_refused("later.off", "OFF vertex 1 has 0 colour components");
  write("index.off", "COFF\n3 1 0\n0 0 0 -4\n1 0 0 -4\n0 1 0 -4\n" + faces);
  expect_refused("index.off", "OFF vertex 0 has 1 colour components");
  write("face.off", "COFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 9 9\n");
  expect_refused("face.off", "OFF face 0 has 2 colour components");
  write("texture.off", "STOFF\n 5 0\n1\x07\x1f""char\x07\x07""3d\n");
  expect_refused("texture.off", "has texture coordinates (an ST header)");
  // CGAL reads the counts as integers: "0+1" is two of them, so this header is complete
  write("texture_counts.off", "STOFF\n 5 0+1\x07\x1f""char\x07\x07""3d");
  expect_refused("texture_counts.off", "has texture coordinates (an ST header)");
  write("counts.off", "OFF\n3 1+0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(run("smooth " + path("counts.off") + " " + path("out.off") + " --quiet").code, 0);
}
TEST_F(Tool, HugeIndexIsRefused)
{
  write("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 123456789012345678\n");
  expect_refused("index.obj", "index.obj: ");
}
TEST_F(Tool, WriteFailureLeavesNothingBehind)
{
  // a 1 KiB file-size limit makes the write fail part-way, as a full disk would
  ASSERT_EQ(run("noise " + path("cube.off") + " " + path("noisy.off") + " --level 0.2").code, 0);
  write("out.off", "precious");
  const std::size_t before = file_count();
  const std::string command = "ulimit -f 1; " + std::string(FPSMOOTH_BINARY) + " smooth " + path("noisy.off") + " " +
                              path("out.off") + " --quiet 2>" + path("err.txt");
  const int status = std::system(("bash -c '" + command + "'").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(slurp(path("err.txt")).find("could not be written"), std::string::npos) << slurp(path("err.txt"));
  fs::remove(path("err.txt"));
  EXPECT_EQ(slurp(path("out.off")), "precious");
  EXPECT_EQ(file_count(), before);
}
TEST_F(Tool, FullDiskIsAClearError)
{
  const fs::path small = dir / "small_disk";
  fs::create_directories(small);
  if(std::system(("mount -t tmpfs -o size=4k tmpfs " + small.string() + " 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root); WriteFailureLeavesNothingBehind covers the path";
  ASSERT_EQ(run("noise " + path("cube.off") + " " + path("noisy.off") + " --level 0.2").code, 0);
  const std::string out = (small / "out.off").string();
  const Tool_run r = run("smooth " + path("noisy.off") + " " + out + " --quiet");
  const bool left_empty = fs::is_empty(small);
  std::system(("umount " + small.string()).c_str());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("could not be written"), std::string::npos) << r.err;
  EXPECT_TRUE(left_empty);
}
TEST_F(Tool, UnwritableFolderIsAClearError)
{
  const Tool_run r = run("smooth " + path("cube.off") + " /proc/fpsmooth_out.off");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/proc/fpsmooth_out.off"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}
TEST_F(Tool, InterruptLeavesNoOutput)
{
  fpsmooth::write_mesh_atomically(fpsmooth::make_grid_cube(100), path("big.off"));
  for(int signal_number : {SIGINT, SIGTERM})
  {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if(pid == 0)
    {
      const std::string in = path("big.off"), out = path("out.off");
      ::execl(FPSMOOTH_BINARY, FPSMOOTH_BINARY, "smooth", in.c_str(), out.c_str(), "--iterations", "100000",
              "--unbounded", "--quiet", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::usleep(800 * 1000); // well into the smoothing
    ::kill(pid, signal_number);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << status;
    EXPECT_FALSE(fs::exists(path("out.off")));
    EXPECT_EQ(file_count(), 2u); // cube.off and big.off, no temporary
  }
}
TEST_F(Tool, UnknownInputExtension)
{
  write("mesh.xyz", "0 0 0\n");
  expect_refused("mesh.xyz", "unknown extension");
}
TEST_F(Tool, UnknownOutputExtension)
{
  const Tool_run r = run("smooth " + path("cube.off") + " " + path("out.abc"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("out.abc"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("out.abc")));
}
TEST_F(Tool, OutputFolderMissing)
{
  const Tool_run r = run("smooth " + path("cube.off") + " " + path("nowhere/out.off"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("folder does not exist"), std::string::npos) << r.err;
}
TEST_F(Tool, BadOptionValuesAreUsageErrors)
{
  for(const std::string options :
      {"--iterations 0", "--filter bogus", "--sigma -1", "--sigma abc", "--sigma nan", "--sigma inf", "--sigma 1e999",
       "--vertex-steps 0", "--tolerance -1", "--tolerance nan", "--sharp-angle 200", "--sharp-angle nan",
       "--threads -2", "--range-sigma nan", "--spatial-sigma -inf", "--tangential nan", "--displacement-bound -1",
       "--displacement-bound nan", "--unbounded --displacement-bound 1"})
  {
    const Tool_run r = run("smooth " + path("cube.off") + " " + path("out.off") + " " + options);
    EXPECT_EQ(r.code, 1) << options << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("out.off"))) << options;
    EXPECT_EQ(r.err.find("1797693"), std::string::npos) << options << ": " << r.err; // no 300-digit bound
  }
  const Tool_run negative = run("smooth " + path("cube.off") + " " + path("out.off") + " --sigma -1");
  EXPECT_NE(negative.err.find("must be a positive number"), std::string::npos) << negative.err;
  EXPECT_EQ(run("noise " + path("cube.off") + " " + path("n.off") + " --level nan").code, 1);
  EXPECT_EQ(run("smooth " + path("cube.off")).code, 1);
  EXPECT_EQ(run("noise " + path("cube.off") + " " + path("n.off")).code, 1); // --level is required
  EXPECT_EQ(run("frobnicate").code, 1);
  EXPECT_EQ(run("").code, 1);
}
TEST_F(Tool, OutputEqualToInputNeedsInPlace)
{
  const std::string before = slurp(path("cube.off"));
  Tool_run r = run("noise " + path("cube.off") + " " + path("cube.off") + " --level 0.3");
  EXPECT_EQ(r.code, 1);
  r = run("smooth " + path("cube.off") + " " + path("cube.off"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--in-place"), std::string::npos);
  EXPECT_EQ(slurp(path("cube.off")), before);
  ASSERT_EQ(run("noise " + path("cube.off") + " " + path("noisy.off") + " --level 0.3").code, 0);
  const std::string noisy = slurp(path("noisy.off"));
  r = run("smooth " + path("noisy.off") + " " + path("noisy.off") + " --in-place --quiet");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(path("noisy.off")), noisy);
}
TEST_F(Tool, FailedRunLeavesAnExistingOutputUntouched)
{
  write("out.off", "precious");
  write("bad.off", "OFF\n3 1 0\n0 0 0\n");
  const Tool_run r = run("smooth " + path("bad.off") + " " + path("out.off"));
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(slurp(path("out.off")), "precious");
}
TEST_F(Tool, SmoothWritesEveryFormatWithoutLeftovers)
{
  ASSERT_EQ(run("noise " + path("cube.off") + " " + path("noisy.off") + " --level 0.3 --seed 4").code, 0);
  for(const std::string ext : {"off", "obj", "ply", "stl"})
  {
    const std::string out = path("smoothed." + ext);
    const Tool_run r = run("smooth " + path("noisy.off") + " " + out + " --quiet --iterations 5");
    ASSERT_EQ(r.code, 0) << r.err;
    const Mesh result = fpsmooth::read_triangle_mesh(out);
    EXPECT_EQ(result.num_faces(), fpsmooth::make_grid_cube(4).num_faces()) << ext;
  }
  EXPECT_EQ(file_count(), 6u); // cube, noisy and the four outputs: no temporary files
  const Tool_run r = run("compare " + path("noisy.off") + " " + path("smoothed.ply") + " --json");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("\"mean_normal_angle_degrees\""), std::string::npos);
}
TEST_F(Tool, FullPrecisionRoundTrip)
{
  ASSERT_EQ(run("noise " + path("cube.off") + " " + path("noisy.off") + " --level 0.3 --seed 4").code, 0);
  const Mesh noisy = fpsmooth::read_triangle_mesh(path("noisy.off"));
  for(const std::string ext : {"obj", "ply", "stl"})
  {
    ASSERT_EQ(run("noise " + path("noisy.off") + " " + path("copy." + ext) + " --level 0").code, 0);
    const Mesh copy = fpsmooth::read_triangle_mesh(path("copy." + ext));
    ASSERT_EQ(copy.num_vertices(), noisy.num_vertices()) << ext;
    std::multiset<std::array<double, 3>> a, b; // STL does not keep the vertex order
    for(auto v : noisy.vertices())
      a.insert({noisy.point(v).x(), noisy.point(v).y(), noisy.point(v).z()});
    for(auto v : copy.vertices())
      b.insert({copy.point(v).x(), copy.point(v).y(), copy.point(v).z()});
    EXPECT_EQ(a, b) << ext;
  }
}
TEST_F(Tool, NoiseIsReproducible)
{
  ASSERT_EQ(run("noise " + path("cube.off") + " " + path("a.off") + " --level 0.2 --seed 9").code, 0);
  ASSERT_EQ(run("noise " + path("cube.off") + " " + path("b.off") + " --level 0.2 --seed 9").code, 0);
  ASSERT_EQ(run("noise " + path("cube.off") + " " + path("c.off") + " --level 0.2 --seed 10 --direction random").code, 0);
  EXPECT_EQ(slurp(path("a.off")), slurp(path("b.off")));
  EXPECT_NE(slurp(path("a.off")), slurp(path("c.off")));
  const auto c = fpsmooth::compare_meshes(fpsmooth::read_triangle_mesh(path("cube.off")),
                                          fpsmooth::read_triangle_mesh(path("a.off")));
  EXPECT_GT(c.ev_per_edge, 0.05);
  EXPECT_LT(c.ev_per_edge, 0.4);
}
TEST_F(Tool, CompareRefusesMismatchedMeshes)
{
  fpsmooth::write_mesh_atomically(fpsmooth::make_grid_cube(3), path("small.off"));
  const Tool_run r = run("compare " + path("cube.off") + " " + path("small.off"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("faces"), std::string::npos);
}
TEST_F(Tool, DemoPrintsATableAndWritesTheMeshes)
{
  const Tool_run r = run("demo " + path("demo"));
  ASSERT_EQ(r.code, 0) << r.err;
  for(const char* row : {"noisy", "feature", "mean", "median", "nearest"})
    EXPECT_NE(r.out.find(row), std::string::npos) << row;
  for(const char* file : {"cube.off", "cube_noisy.off", "cube_feature.off", "cube_mean.off"})
    EXPECT_TRUE(fs::exists(path("demo/") + file)) << file;
}
TEST_F(Tool, HelpAndVersion)
{
  for(const char* sub : {"smooth", "noise", "compare", "demo"})
    EXPECT_EQ(run(std::string(sub) + " --help").code, 0) << sub;
  const Tool_run r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("fpsmooth"), std::string::npos);
}
TEST_F(Tool, FeatureOutWritesFaceColoursAndCellData)
{
  // a clean cube (fine enough for its faces to be mostly flat ones): s is 0 on faces
  // away from the cube's edges and large beside them
  fpsmooth::write_mesh_atomically(fpsmooth::make_grid_cube(12), path("cube12.off"));
  ASSERT_EQ(run("smooth " + path("cube12.off") + " " + path("out.off") + " --quiet --feature-out " + path("s.ply")).code,
            0);
  const Mesh colored = fpsmooth::read_triangle_mesh(path("s.ply"));
  EXPECT_EQ(colored.num_faces(), fpsmooth::make_grid_cube(12).num_faces());
  std::istringstream ply(slurp(path("s.ply")));
  std::string line;
  while(std::getline(ply, line) && line != "end_header")
    ;
  for(std::size_t v = 0; v < colored.num_vertices(); ++v)
    std::getline(ply, line);
  std::size_t zero = 0, large = 0;
  for(std::size_t f = 0; f < colored.num_faces(); ++f)
  {
    int n, a, b, c, red, green, blue;
    double s;
    ASSERT_TRUE(ply >> n >> a >> b >> c >> red >> green >> blue >> s);
    zero += (s == 0 && blue == 255 && red == 0);
    large += (s > 0.5);
  }
  EXPECT_GT(zero, 0u);
  EXPECT_GT(large, 0u);
  ASSERT_EQ(run("smooth " + path("cube12.off") + " " + path("out.off") + " --quiet --feature-out " + path("s.vtk")).code,
            0);
  const std::string vtk = slurp(path("s.vtk"));
  EXPECT_NE(vtk.find("CELL_DATA " + std::to_string(colored.num_faces()) + "\nSCALARS feature_measure double 1"),
            std::string::npos);
}
TEST_F(Tool, FeatureOutIsCheckedBeforeAnyWork)
{
  expect_refused_with_args("smooth " + path("cube.off") + " " + path("out.off") + " --feature-out " + path("s.txt"),
                           "expected .ply or .vtk");
  EXPECT_FALSE(fs::exists(path("out.off")));
  EXPECT_EQ(run("smooth " + path("cube.off") + " " + path("out.ply") + " --feature-out " + path("out.ply")).code, 1);
  EXPECT_FALSE(fs::exists(path("out.ply")));
}
TEST_F(Tool, HistogramDrawsFiftyBinsAndTheAutomaticSigma)
{
  ASSERT_EQ(run("noise " + path("cube.off") + " " + path("noisy.off") + " --level 0.2").code, 0);
  ASSERT_EQ(run("histogram " + path("noisy.off") + " " + path("s.svg")).code, 0);
  const std::string svg = slurp(path("s.svg"));
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  std::size_t bars = 0;
  for(std::size_t at = svg.find("fill=\"#4a78b5\""); at != std::string::npos; at = svg.find("fill=\"#4a78b5\"", at + 1))
    ++bars;
  EXPECT_EQ(bars, 50u);
  EXPECT_NE(svg.find("automatic sigma = "), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  expect_refused_with_args("histogram " + path("noisy.off") + " " + path("s.png"), "give a .svg file");
}
