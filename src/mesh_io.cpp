// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "mesh_io.h"

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
namespace PMP = CGAL::Polygon_mesh_processing;

namespace fpsmooth {
namespace {

std::string lower_extension(const std::string& path)
{
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

void check_readable_file(const std::string& path)
{
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if(!fs::exists(status))
    throw File_error(path, "no such file");
  if(fs::is_directory(status))
    throw File_error(path, "is a folder, not a mesh file");
  std::ifstream probe(path, std::ios::binary);
  if(!probe)
    throw File_error(path, "cannot be opened for reading");
  if(probe.peek() == std::ifstream::traits_type::eof())
    throw File_error(path, "is empty");
}

void check_soup(const std::string& path, const std::vector<Point>& points,
                const std::vector<std::vector<std::size_t>>& polygons)
{
  if(polygons.empty())
    throw File_error(path, "contains no faces");
  for(const Point& p : points)
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw File_error(path, "has a vertex with a NaN or infinite coordinate");
  for(std::size_t f = 0; f < polygons.size(); ++f)
  {
    if(polygons[f].size() != 3)
      throw File_error(path, "face " + std::to_string(f) + " has " + std::to_string(polygons[f].size()) +
                               " vertices; only triangle meshes are supported");
    for(std::size_t v : polygons[f])
      if(v >= points.size())
        throw File_error(path, "face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                 " but there are only " + std::to_string(points.size()));
  }
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
    throw File_error(path, "is not an oriented manifold triangle mesh (non-manifold edges or vertices, "
                           "inconsistent orientation or repeated vertices in a face)");
}

// A name in the folder of `path`, hidden and unlikely to exist, with the same extension
// so that CGAL picks the same format.
std::string temporary_sibling(const std::string& path)
{
  const fs::path target(path);
  std::random_device rd;
  const std::string name = "." + target.stem().string() + ".fpsmooth-tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(rd()) + target.extension().string();
  return (target.parent_path() / name).string();
}

bool write_mesh_stream(const Mesh& mesh, const std::string& path, const std::string& ext)
{
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  if(!os)
    return false;
  const auto np = CGAL::parameters::stream_precision(17);
  bool ok = false;
  if(ext == ".off")
    ok = CGAL::IO::write_OFF(os, mesh, np);
  else if(ext == ".obj")
    ok = CGAL::IO::write_OBJ(os, mesh, np);
  else if(ext == ".ply")
    ok = CGAL::IO::write_PLY(os, mesh, np.use_binary_mode(true));
  else if(ext == ".stl")
    ok = CGAL::IO::write_STL(os, mesh, np.use_binary_mode(false));
  os.flush();
  ok = ok && os.good();
  os.close();
  return ok && !os.fail();
}

} // namespace

bool has_mesh_extension(const std::string& path)
{
  const std::string ext = lower_extension(path);
  return ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl";
}

Mesh read_triangle_mesh(const std::string& path)
{
  if(!has_mesh_extension(path))
    throw File_error(path, "unknown extension '" + fs::path(path).extension().string() +
                             "' (expected .off, .obj, .ply or .stl)");
  check_readable_file(path);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)))
    throw File_error(path, "is malformed or truncated: the " + lower_extension(path).substr(1) +
                             " reader could not parse it");
  check_soup(path, points, polygons);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return mesh;
}

void check_output_path(const std::string& path)
{
  if(!has_mesh_extension(path))
    throw File_error(path, "unknown output extension '" + fs::path(path).extension().string() +
                             "' (expected .off, .obj, .ply or .stl)");
  fs::path folder = fs::path(path).parent_path();
  if(folder.empty())
    folder = ".";
  std::error_code ec;
  if(!fs::is_directory(folder, ec))
    throw File_error(path, "the output folder does not exist");
  if(::access(folder.c_str(), W_OK) != 0)
    throw File_error(path, "the output folder is not writable");
  if(fs::is_directory(path, ec))
    throw File_error(path, "is a folder");
}

void write_mesh_atomically(const Mesh& mesh, const std::string& path)
{
  check_output_path(path);
  const std::string temporary = temporary_sibling(path);
  if(!write_mesh_stream(mesh, temporary, lower_extension(path)))
  {
    std::remove(temporary.c_str());
    throw File_error(path, "could not be written (disk full or write error)");
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if(ec)
  {
    std::remove(temporary.c_str());
    throw File_error(path, "could not be put in place: " + ec.message());
  }
}

} // namespace fpsmooth
