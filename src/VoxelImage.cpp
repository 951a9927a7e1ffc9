// SPDX-License-Identifier: BSD-3-Clause
#include "VoxelImage.hpp"
#include "Deck.hpp"
#include <hdf5.h>
#include <algorithm>
#include <cmath>
#include <limits>

namespace Isph {

VoxelImage readVoxelImage(const std::string& path, const std::string& dataset, const std::string& key) {
  H5E_auto2_t handler;
  void* data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &handler, &data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our messages, not HDF5's stack
  struct Restore {
    H5E_auto2_t h;
    void* d;
    ~Restore() { H5Eset_auto2(H5E_DEFAULT, h, d); }
  } restore{handler, data};
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw DeckError("key '" + key + "': cannot read '" + path + "' as HDF5");
  const hid_t ds = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  if (ds < 0) {
    H5Fclose(file);
    throw DeckError("key '" + key + "': '" + path + "' has no dataset '" + dataset + "'");
  }
  const hid_t space = H5Dget_space(ds), type = H5Dget_type(ds);
  const int rank = H5Sget_simple_extent_ndims(space);
  const H5T_class_t cls = H5Tget_class(type);
  hsize_t dims[3] = {0, 0, 0};
  std::string why;
  if (rank != 3)
    why = "is " + std::to_string(rank) + "-dimensional: a voxel image is a 3D array [z][y][x]";
  else if (cls != H5T_INTEGER)
    why = "is not of an integer type: a voxel image holds 0 (fluid) and non-zero (solid)";
  VoxelImage im;
  if (why.empty()) {
    H5Sget_simple_extent_dims(space, dims, nullptr);
    im.n = {static_cast<int>(dims[2]), static_cast<int>(dims[1]), static_cast<int>(dims[0])};
    im.solid.resize(static_cast<std::size_t>(im.size()));
    if (im.size() == 0)
      why = "is empty";
    else if (H5Dread(ds, H5T_NATIVE_UCHAR, H5S_ALL, H5S_ALL, H5P_DEFAULT, im.solid.data()) < 0)
      why = "could not be read as bytes";
  }
  auto attribute = [&](const char* name, int count, double* out) {
    if (!why.empty()) return;
    const hid_t a = H5Aexists(ds, name) > 0 ? H5Aopen(ds, name, H5P_DEFAULT) : -1;
    const hid_t as = a >= 0 ? H5Aget_space(a) : -1;
    if (a < 0 || H5Sget_simple_extent_npoints(as) != count || H5Aread(a, H5T_NATIVE_DOUBLE, out) < 0)
      why = std::string("needs the attribute '") + name + "' (" + (count == 1 ? "a number" : "3 numbers") + ")";
    if (as >= 0) H5Sclose(as);
    if (a >= 0) H5Aclose(a);
  };
  attribute("voxel_size", 1, &im.h);
  attribute("origin", 3, im.origin.data());
  if (why.empty() && !(im.h > 0.0 && std::isfinite(im.h))) why = "has a voxel_size that is not > 0";
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(ds);
  H5Fclose(file);
  if (!why.empty()) throw DeckError("key '" + key + "': dataset '" + dataset + "' of '" + path + "' " + why);
  return im;
}

namespace {

/// 1D squared distance transform of f (Felzenszwalb & Huttenlocher), unit spacing: f becomes
/// min_p (q - p)^2 + f(p); d, v, z are scratch of n, n and n + 1 entries.
void transform1d(std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  constexpr double inf = std::numeric_limits<double>::infinity();
  int first = 0;
  while (first < n && f[first] == inf) ++first;
  if (first == n) return;  // nothing to be near: all infinite
  int k = 0;
  v[0] = first;
  z[0] = -inf;
  z[1] = inf;
  auto cross = [&](int q, int p) { return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p)); };
  for (int q = first + 1; q < n; ++q) {
    if (f[q] == inf) continue;
    double s = cross(q, v[k]);
    while (s <= z[k]) s = cross(q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = (q - v[k]) * double(q - v[k]) + f[v[k]];
  }
  f.swap(d);
}

/// Squared distance (in voxels) from each voxel to the nearest voxel where `target` holds.
std::vector<double> squaredDistanceTo(const VoxelImage& im, bool target_solid) {
  const auto [nx, ny, nz] = im.n;
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> g(static_cast<std::size_t>(im.size()));
  for (std::size_t i = 0; i < g.size(); ++i) g[i] = (im.solid[i] != 0) == target_solid ? 0.0 : inf;
  const int m = std::max({nx, ny, nz});
  std::vector<double> f, d(m);
  std::vector<int> v(m);
  std::vector<double> z(m + 1);
  auto pass = [&](int len, long long stride, long long lines, auto first) {
    f.resize(len);
    d.resize(len);
    for (long long l = 0; l < lines; ++l) {
      const long long base = first(l);
      for (int q = 0; q < len; ++q) f[q] = g[base + q * stride];
      transform1d(f, d, v, z);
      for (int q = 0; q < len; ++q) g[base + q * stride] = f[q];
    }
  };
  const long long sx = 1, sy = nx, sz = static_cast<long long>(nx) * ny;
  pass(nx, sx, static_cast<long long>(ny) * nz, [&](long long l) { return l * nx; });
  pass(ny, sy, static_cast<long long>(nx) * nz, [&](long long l) { return (l / nx) * sz + (l % nx); });
  pass(nz, sz, static_cast<long long>(nx) * ny, [&](long long l) { return l; });
  return g;
}

}  // namespace

std::vector<float> signedDistance(const VoxelImage& im) {
  const auto to_solid = squaredDistanceTo(im, true), to_fluid = squaredDistanceTo(im, false);
  std::vector<float> s(static_cast<std::size_t>(im.size()));
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool solid = im.solid[i] != 0;
    const double d2 = solid ? to_fluid[i] : to_solid[i];
    if (!std::isfinite(d2)) {
      s[i] = solid ? -1e30f : 1e30f;
      continue;
    }
    const double d = (std::sqrt(d2) - 0.5) * im.h;
    s[i] = static_cast<float>(solid ? -d : d);
  }
  return s;
}

}  // namespace Isph
