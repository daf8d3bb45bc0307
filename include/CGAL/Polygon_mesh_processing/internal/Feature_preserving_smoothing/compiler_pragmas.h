// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The pragmas the kernels need, for the compilers that know them and silent elsewhere.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_COMPILER_PRAGMAS_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_FPS_COMPILER_PRAGMAS_H

// Between BEGIN and END, every a * b + c is rounded twice, never fused into one
// multiply-add, whatever -ffp-contract the including project uses: the SIMD lanes of
// filtered_faces_block() equal the scalar filtered_face() bit for bit only if both
// round alike (test/test_face_statistics_lanes.cpp, built with -ffp-contract=fast too).
#if defined(__clang__)
#define CGAL_FPS_BEGIN_UNFUSED_ARITHMETIC _Pragma("float_control(push)") _Pragma("clang fp contract(off)")
#define CGAL_FPS_END_UNFUSED_ARITHMETIC _Pragma("float_control(pop)")
#elif defined(__GNUC__)
#define CGAL_FPS_BEGIN_UNFUSED_ARITHMETIC _Pragma("GCC push_options") _Pragma("GCC optimize(\"fp-contract=off\")")
#define CGAL_FPS_END_UNFUSED_ARITHMETIC _Pragma("GCC pop_options")
#else
#define CGAL_FPS_BEGIN_UNFUSED_ARITHMETIC
#define CGAL_FPS_END_UNFUSED_ARITHMETIC
#endif

// Unrolls the loop that follows completely (the sorting networks' fixed exchanges).
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 8)
#define CGAL_FPS_UNROLL_FULLY _Pragma("GCC unroll 256")
#else
#define CGAL_FPS_UNROLL_FULLY
#endif

#endif
