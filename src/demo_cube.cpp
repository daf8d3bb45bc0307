// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "demo_cube.h"

#include <array>
#include <map>

namespace fpsmooth {

Mesh make_grid_cube(int n)
{
  Mesh mesh;
  std::map<std::array<int, 3>, Mesh::Vertex_index> vertex_at;
  auto vertex = [&](std::array<int, 3> c) {
    auto it = vertex_at.find(c);
    if(it != vertex_at.end())
      return it->second;
    const auto v = mesh.add_vertex(Point(double(c[0]) / n, double(c[1]) / n, double(c[2]) / n));
    vertex_at.emplace(c, v);
    return v;
  };
  // each side: the fixed axis, its value (0 or n), and two in-plane axes ordered so
  // that (u x w) points outward
  for(int axis = 0; axis < 3; ++axis)
    for(int side = 0; side < 2; ++side)
    {
      const int u = (axis + (side ? 1 : 2)) % 3;
      const int w = (axis + (side ? 2 : 1)) % 3;
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j)
        {
          std::array<Mesh::Vertex_index, 4> q;
          const int corner[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
          for(int k = 0; k < 4; ++k)
          {
            std::array<int, 3> c{};
            c[axis] = side * n;
            c[u] = corner[k][0];
            c[w] = corner[k][1];
            q[k] = vertex(c);
          }
          mesh.add_face(q[0], q[1], q[2]);
          mesh.add_face(q[0], q[2], q[3]);
        }
    }
  return mesh;
}

} // namespace fpsmooth
