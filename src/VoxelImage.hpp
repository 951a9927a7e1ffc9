// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief A 3D voxel image of solid and fluid (what CT and MRI give users) as a geometry: read
/// from an HDF5 dataset of integers (non-zero: solid), with its voxel size and the position of
/// voxel (0, 0, 0)'s centre; its signed distance at the voxel centres (> 0 in the fluid) by an
/// exact Euclidean distance transform (Felzenszwalb & Huttenlocher 2012), the surface taken
/// half a voxel from the centres of the other phase. src/Geometry.hpp interpolates it.
#include <array>
#include <string>
#include <vector>

namespace Isph {

struct VoxelImage {
  std::array<int, 3> n{};            ///< voxels along x, y, z (the dataset's dimensions, slowest first: z, y, x)
  double h = 0.0;                    ///< voxel size
  std::array<double, 3> origin{};    ///< centre of voxel (0, 0, 0)
  std::vector<unsigned char> solid;  ///< x fastest
  long long size() const { return static_cast<long long>(n[0]) * n[1] * n[2]; }
};

/// Reads dataset `dataset` of `path` (a 3D integer array, indexed [z][y][x], with the attributes
/// voxel_size and origin: 3 numbers, the centre of voxel (0, 0, 0) as x y z); DeckError naming
/// `key` if the file, the dataset, its rank, its type or an attribute is wrong.
VoxelImage readVoxelImage(const std::string& path, const std::string& dataset, const std::string& key);

/// The signed distance at the voxel centres (x fastest): + in the fluid, - in the solid, the
/// distance to the nearest centre of the other phase less h/2 (all fluid: +1e30).
std::vector<float> signedDistance(const VoxelImage& image);

}  // namespace Isph
