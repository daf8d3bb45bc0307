// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fpsmooth binary end to end: exit codes, one-line messages, no output left behind on
// any error path, options, and the happy paths. (The reader's guards one by one:
// test_reading.cpp; the metrics: test_metrics.cpp.)

#include "demo_cube.h"
#include "mesh_io.h"
#include "metrics.h"
#include "temporary_folder.h"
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

// ---------------------------------------------------------------------------------
namespace {

struct Tool_run
{
  int code;
  std::string out, err;
};

class Tool : public Temporary_folder_test
{
protected:
  Tool_run run(const std::string& args) const
  {
    const std::string out = path("stdout.txt"), err = path("stderr.txt");
    const int status = std::system((std::string(FPSMOOTH_BINARY) + " " + args + " >" + out + " 2>" + err).c_str());
    Tool_run r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
    fs::remove(out);
    fs::remove(err);
    return r;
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
TEST_F(Tool, MalformedFileExitsWithTwoAndOneLine)
{
  write("truncated.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n");
  expect_refused("truncated.off", "malformed or truncated");
}
TEST_F(Tool, FolderAsInput)
{
  fs::create_directories(path("folder.off"));
  expect_refused("folder.off", "is a folder");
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
       "--threads -2", "--range-sigma nan", "--spatial-sigma -inf", "--tangential nan", "--untangle 2",
       "--noise-corrections 11", "--surface-reading -1", "--surface-reading nan", "--displacement-bound -1",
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
TEST_F(Tool, FlatTrianglePathGivesTheMeshPathsResultBitForBit)
{
  // a clean triangle file is smoothed on flat arrays; --feature-out needs the CGAL mesh,
  // so it takes the halfedge path: both outputs must be the same bytes
  ASSERT_EQ(run("noise " + path("cube.off") + " " + path("noisy.ply") + " --level 0.3 --seed 4").code, 0);
  for(const std::string extra : {"", " --threads 2"})
  {
    ASSERT_EQ(run("smooth " + path("noisy.ply") + " " + path("flat.ply") + " --quiet" + extra).code, 0);
    ASSERT_EQ(run("smooth " + path("noisy.ply") + " " + path("mesh.ply") + " --quiet --feature-out " + path("s.ply") +
                  extra).code,
              0);
    EXPECT_EQ(slurp(path("flat.ply")), slurp(path("mesh.ply"))) << extra;
    EXPECT_NE(slurp(path("flat.ply")), slurp(path("noisy.ply")));
  }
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
