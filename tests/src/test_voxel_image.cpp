// SPDX-License-Identifier: BSD-3-Clause
// The voxel image's signed distance (src/VoxelImage.cpp): exact for a solid half-space (the
// surface on the voxel faces), within half a voxel of a sphere's exact distance (the surface half
// a voxel from the other phase's centres), negative inside, and +infinity-like without solid.
#include <src/VoxelImage.hpp>
#include <gtest/gtest.h>
#include <cmath>

using namespace Isph;

namespace {
VoxelImage image(int n, double h) {
  VoxelImage im;
  im.n = {n, n + 3, n + 5};  // not a cube: the axes must not be mixed up
  im.h = h;
  im.solid.assign(static_cast<std::size_t>(im.size()), 0);
  return im;
}
std::size_t at(const VoxelImage& im, int x, int y, int z) {
  return x + static_cast<std::size_t>(im.n[0]) * (y + static_cast<std::size_t>(im.n[1]) * z);
}
}  // namespace

TEST(VoxelImage, HalfSpaceIsExactAlongEachAxis) {
  for (int axis = 0; axis < 3; ++axis) {
    VoxelImage im = image(12, 0.5);
    for (int z = 0; z < im.n[2]; ++z)
      for (int y = 0; y < im.n[1]; ++y)
        for (int x = 0; x < im.n[0]; ++x) im.solid[at(im, x, y, z)] = (axis == 0 ? x : axis == 1 ? y : z) < 4;
    const auto phi = signedDistance(im);
    double worst = 0.0;
    for (int z = 0; z < im.n[2]; ++z)
      for (int y = 0; y < im.n[1]; ++y)
        for (int x = 0; x < im.n[0]; ++x) {
          const int c = axis == 0 ? x : axis == 1 ? y : z;
          const double exact = (c + 0.5 - 4.0) * im.h;  // the face between voxels 3 and 4
          worst = std::max(worst, std::abs(phi[at(im, x, y, z)] - exact));
        }
    EXPECT_LT(worst, 1e-6) << "axis " << axis;
  }
}

TEST(VoxelImage, SphereWithinHalfAVoxel) {
  VoxelImage im = image(32, 0.1);
  const double c[3] = {1.55, 1.7, 1.9}, R = 1.0;
  for (int z = 0; z < im.n[2]; ++z)
    for (int y = 0; y < im.n[1]; ++y)
      for (int x = 0; x < im.n[0]; ++x) im.solid[at(im, x, y, z)] = std::hypot(x * im.h - c[0], y * im.h - c[1], z * im.h - c[2]) < R;
  const auto phi = signedDistance(im);
  double worst = 0.0;
  int wrong_sign = 0;
  for (int z = 0; z < im.n[2]; ++z)
    for (int y = 0; y < im.n[1]; ++y)
      for (int x = 0; x < im.n[0]; ++x) {
        const double exact = std::hypot(x * im.h - c[0], y * im.h - c[1], z * im.h - c[2]) - R;
        const double p = phi[at(im, x, y, z)];
        worst = std::max(worst, std::abs(p - exact));
        wrong_sign += (p > 0.0) != (im.solid[at(im, x, y, z)] == 0);
      }
  EXPECT_LT(worst, 0.5 * im.h + 1e-9) << "the surface half a voxel from the other phase's centres is first order";
  EXPECT_EQ(wrong_sign, 0) << "positive in the fluid, negative in the solid";
}

TEST(VoxelImage, NoSolidIsFarFromEverything) {
  const auto phi = signedDistance(image(6, 1.0));
  for (float p : phi) EXPECT_GT(p, 1e29f);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
