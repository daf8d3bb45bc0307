#!/usr/bin/python3
"""A noisy triangle mesh of any size without a mesh library: a torus of square cross
section (four flat bands meeting at four circular sharp edges), a closed periodic grid of
NU x NV vertices and 2 NU NV faces, its vertices moved along the surface's normal (the
bisector at the sharp edges) by Gaussian noise of LEVEL mean edge lengths, written as the
binary little-endian PLY of floats that MeshLab writes. For issue 12's scale goal, whose
100 M-face mesh is too large for CGAL's subdivision on this machine.

    python3 bench/square_torus.py OUT.ply --faces 100000000 [--level 0.2] [--seed 1]

The grid has NV = 4 k vertices around the square and NU = 2 NV around the axis, the
square's side chosen so that both edge directions have the same length on the torus'
middle circle; --faces is rounded to the nearest 2 NU NV = 64 k^2 (100 M: k = 1250).
"""
import argparse
import math

import numpy as np


def grid_size(faces):
    """(NU, NV) with NV a multiple of 4, NU = 2 NV and 2 NU NV close to `faces`."""
    k = max(1, round(math.sqrt(faces / 64.0)))
    return 8 * k, 4 * k


def square_torus(nu, nv, radius=1.0):
    """Points (nu * nv, 3) and normals of the square-section torus, vertex (i, j) at
    index i * nv + j: i around the axis, j around the square."""
    side = 2.0 * math.pi * radius * nv / (4.0 * nu)  # edges of one length on the middle circle
    half = side / 2.0
    s = np.arange(nv) / nv * 4.0  # position around the square, in sides
    k = np.floor(s).astype(np.int64)
    f = s - k
    # (r, z) along the four sides, counter-clockwise from the outer bottom corner
    starts = np.array([[radius + half, -half], [radius + half, half], [radius - half, half], [radius - half, -half]])
    ends = np.roll(starts, -1, axis=0)
    rz = starts[k] + f[:, None] * (ends[k] - starts[k])
    side_normals = np.array([[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]])
    nrz = side_normals[k]
    corner = f == 0.0
    nrz[corner] = side_normals[k[corner]] + side_normals[(k[corner] - 1) % 4]
    nrz /= np.linalg.norm(nrz, axis=1)[:, None]
    u = np.arange(nu) / nu * 2.0 * math.pi
    cos_u, sin_u = np.cos(u)[:, None], np.sin(u)[:, None]
    points = np.empty((nu, nv, 3))
    points[:, :, 0] = cos_u * rz[None, :, 0]
    points[:, :, 1] = sin_u * rz[None, :, 0]
    points[:, :, 2] = rz[None, :, 1]
    normals = np.empty((nu, nv, 3))
    normals[:, :, 0] = cos_u * nrz[None, :, 0]
    normals[:, :, 1] = sin_u * nrz[None, :, 0]
    normals[:, :, 2] = nrz[None, :, 1]
    return points.reshape(-1, 3), normals.reshape(-1, 3)


def grid_triangles(nu, nv):
    """The two triangles of every grid cell, outward for the orientation above."""
    i = np.arange(nu, dtype=np.int64)[:, None]
    j = np.arange(nv, dtype=np.int64)[None, :]
    a = i * nv + j
    b = ((i + 1) % nu) * nv + j
    c = ((i + 1) % nu) * nv + (j + 1) % nv
    d = i * nv + (j + 1) % nv
    triangles = np.empty((nu, nv, 2, 3), dtype=np.int32)
    triangles[:, :, 0, 0], triangles[:, :, 0, 1], triangles[:, :, 0, 2] = a, b, c
    triangles[:, :, 1, 0], triangles[:, :, 1, 1], triangles[:, :, 1, 2] = a, c, d
    return triangles.reshape(-1, 3)


def mean_edge_length(points, triangles, sample=1_000_000):
    """The mean length of the triangles' edges (over a sample of faces when there are more)."""
    step = max(1, len(triangles) // sample)
    t = triangles[::step]
    lengths = [np.linalg.norm(points[t[:, (e + 1) % 3]] - points[t[:, e]], axis=1) for e in range(3)]
    return float(np.mean(np.concatenate(lengths)))


def write_binary_ply(path, points, triangles):
    faces = np.empty(len(triangles), dtype=[("n", "u1"), ("v", "<i4", (3,))])
    faces["n"] = 3
    faces["v"] = triangles
    with open(path, "wb") as f:
        f.write((f"ply\nformat binary_little_endian 1.0\nelement vertex {len(points)}\n"
                 "property float x\nproperty float y\nproperty float z\n"
                 f"element face {len(triangles)}\nproperty list uchar int vertex_indices\nend_header\n").encode())
        points.astype("<f4").tofile(f)
        faces.tofile(f)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out", help="the PLY file to write")
    p.add_argument("--faces", type=int, default=100_000_000, help="about this many faces (default 100 M)")
    p.add_argument("--level", type=float, default=0.2, help="noise, in mean edge lengths (default 0.2)")
    p.add_argument("--seed", type=int, default=1)
    args = p.parse_args()
    nu, nv = grid_size(args.faces)
    points, normals = square_torus(nu, nv)
    triangles = grid_triangles(nu, nv)
    sigma = args.level * mean_edge_length(points, triangles)
    points += normals * np.random.default_rng(args.seed).normal(0.0, sigma, len(points))[:, None]
    del normals
    write_binary_ply(args.out, points, triangles)
    print(f'{{"faces": {len(triangles)}, "vertices": {len(points)}, "noise": {sigma}}}')


if __name__ == "__main__":
    main()
