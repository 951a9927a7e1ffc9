// SPDX-License-Identifier: BSD-3-Clause
// The voxel image's signed distance (src/VoxelImage.cpp): exact for a solid half-space (the
// surface on the voxel faces), within half a voxel of a sphere's exact distance (the surface half
// a voxel from the other phase's centres), negative inside, and +infinity-like without solid;
// the geometry's distance from it (src/Geometry.hpp: to the field's zero level set) unbiased
// around a sphere, where the field itself is short by a good part of a voxel.
#include <src/Geometry.hpp>
#include <src/VoxelImage.hpp>
#include <gtest/gtest.h>
#include <cmath>
#include <random>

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
/// f(x, y, z, k) for every voxel, k its index in the image.
template <class F> void forEachVoxel(const VoxelImage& im, const F& f) {
  for (int z = 0; z < im.n[2]; ++z)
    for (int y = 0; y < im.n[1]; ++y)
      for (int x = 0; x < im.n[0]; ++x) f(x, y, z, at(im, x, y, z));
}
/// The signed distance of voxel (x, y, z)'s centre from the sphere of radius R about c.
double sphereDistance(const VoxelImage& im, const double (&c)[3], double R, int x, int y, int z) {
  return std::hypot(x * im.h - c[0], y * im.h - c[1], z * im.h - c[2]) - R;
}
/// A sphere of radius R (10 voxels) about c, in an image of 32 x 35 x 37 voxels of 0.1.
VoxelImage sphereImage(const double (&c)[3], double R) {
  VoxelImage im = image(32, 0.1);
  forEachVoxel(im, [&](int x, int y, int z, std::size_t k) { im.solid[k] = sphereDistance(im, c, R, x, y, z) < 0.0; });
  return im;
}
}  // namespace

TEST(VoxelImage, HalfSpaceIsExactAlongEachAxis) {
  for (int axis = 0; axis < 3; ++axis) {
    VoxelImage im = image(12, 0.5);
    forEachVoxel(im, [&](int x, int y, int z, std::size_t k) { im.solid[k] = (axis == 0 ? x : axis == 1 ? y : z) < 4; });
    const auto phi = signedDistance(im);
    double worst = 0.0;
    forEachVoxel(im, [&](int x, int y, int z, std::size_t k) {
      const int c = axis == 0 ? x : axis == 1 ? y : z;
      const double exact = (c + 0.5 - 4.0) * im.h;  // the face between voxels 3 and 4
      worst = std::max(worst, std::abs(phi[k] - exact));
    });
    EXPECT_LT(worst, 1e-6) << "axis " << axis;
  }
}

TEST(VoxelImage, SphereWithinHalfAVoxel) {
  const double c[3] = {1.55, 1.7, 1.9}, R = 1.0;
  const VoxelImage im = sphereImage(c, R);
  const auto phi = signedDistance(im);
  double worst = 0.0;
  int wrong_sign = 0;
  forEachVoxel(im, [&](int x, int y, int z, std::size_t k) {
    const double p = phi[k];
    worst = std::max(worst, std::abs(p - sphereDistance(im, c, R, x, y, z)));
    wrong_sign += (p > 0.0) != (im.solid[k] == 0);
  });
  EXPECT_LT(worst, 0.5 * im.h + 1e-9) << "the surface half a voxel from the other phase's centres is first order";
  EXPECT_EQ(wrong_sign, 0) << "positive in the fluid, negative in the solid";
}

TEST(VoxelImage, NoSolidIsFarFromEverything) {
  const auto phi = signedDistance(image(6, 1.0));
  for (float p : phi) EXPECT_GT(p, 1e29f);
}

TEST(VoxelImage, GeometryDistanceAroundASphereIsUnbiased) {
  // a sphere of 10 voxels' radius; points within 4 voxels of its surface, in random directions
  const double c[3] = {1.55, 1.7, 1.9}, R = 1.0;
  const VoxelImage im = sphereImage(c, R);
  const auto phi = signedDistance(im);
  VoxelField f;
  Kokkos::View<float*, MemSpace> d("Isph::Test::phi", phi.size());
  for (std::size_t i = 0; i < phi.size(); ++i) d(i) = phi[i];
  f.phi = d;
  f.h = im.h;
  for (int a = 0; a < 3; ++a) f.n[a] = im.n[a];
  Solid s;
  s.type = Solid::Voxels;
  Box<3> box{};
  for (int a = 0; a < 3; ++a) box.hi[a] = im.n[a] * im.h;
  const Geometry<3> geometry({s}, box, 0.0, f);
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> depth(-4.0 * im.h, 4.0 * im.h);
  double sum = 0.0, sum2 = 0.0, angle_sum = 0.0;
  const int samples = 4000;
  for (int k = 0; k < samples; ++k) {
    double e[3], len = 0.0;
    for (int a = 0; a < 3; ++a) {
      e[a] = normal(rng);
      len += e[a] * e[a];
    }
    len = std::sqrt(len);
    const double t = depth(rng);
    double x[3];
    for (int a = 0; a < 3; ++a) x[a] = c[a] + (R + t) * e[a] / len;
    const SurfacePoint<3> sp = geometry.nearest(x);
    const double err = sp.distance - t;
    sum += err;
    sum2 += err * err;
    double dot = 0.0;
    for (int a = 0; a < 3; ++a) dot += sp.normal[a] * e[a] / len;
    angle_sum += std::acos(std::min(1.0, dot));
  }
  const double mean = sum / samples, rms = std::sqrt(sum2 / samples);
  // the field alone at the voxel centres within 4 voxels of the surface, for contrast
  double field_sum = 0.0;
  int field_n = 0;
  forEachVoxel(im, [&](int x, int y, int z, std::size_t k) {
    const double exact = sphereDistance(im, c, R, x, y, z);
    if (std::abs(exact) > 4.0 * im.h || std::abs(exact) < im.h) return;
    field_sum += std::abs(phi[k]) - std::abs(exact);
    ++field_n;
  });
  const double field_bias = field_sum / field_n;
  std::printf("distance error mean %+.3f rms %.3f voxels, normals %.2f degrees off on average; the field's |phi| at the centres 1-4 voxels "
              "from the surface %+.3f voxels off on average\n",
              mean / im.h, rms / im.h, angle_sum / samples * 180.0 / M_PI, field_bias / im.h);
  EXPECT_LT(field_bias, -0.08 * im.h) << "the field alone is short (what the distance corrects)";
  EXPECT_LT(std::abs(mean), 0.07 * im.h) << "unbiased";
  EXPECT_LT(rms, 0.25 * im.h) << "the voxels' own resolution";
  EXPECT_LT(angle_sum / samples, 8.0 * M_PI / 180.0) << "normals within a few degrees";
}

int main(int argc, char** argv) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
