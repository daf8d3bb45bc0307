// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef FPSMOOTH_NOISE_H
#define FPSMOOTH_NOISE_H

#include "mesh_types.h"

#include <cstdint>

namespace fpsmooth {

enum class Noise_direction { NORMAL, RANDOM };

// Moves every vertex by zero-mean Gaussian noise of standard deviation
// `level * edge_length`: along its (area-weighted) vertex normal, or along a direction
// drawn uniformly on the sphere. The same seed gives the same noise on every platform
// (a 64-bit Mersenne twister and Box-Muller, no library distribution).
void add_gaussian_noise(Mesh& mesh, double level, double edge_length, std::uint64_t seed,
                        Noise_direction direction);

} // namespace fpsmooth

#endif
