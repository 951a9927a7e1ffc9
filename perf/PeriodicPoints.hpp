// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The MLS benchmarks' points: a side^Dim lattice perturbed by 0.25 dx in the periodic unit
/// box, with its periodic images and full neighbour list for Wendland C2 at h = 1.5 dx.
#include <kernels/Lattice.hpp>
#include <kernels/PeriodicImages.hpp>
#include <kernels/WendlandC2.hpp>

namespace IsphPerf {

template <int Dim, class Space = Kokkos::DefaultExecutionSpace> struct PeriodicPoints {
  using Mem = typename Space::memory_space;
  Isph::WendlandC2<Dim> w{1.0};
  Isph::WithImages<Dim, Mem> pts;
  Isph::NeighborList<Mem> list;
  Isph::Neighborhood<Dim, Mem> nb;
  int n = 0;      ///< lattice points (the rows)
  int total = 0;  ///< with their images
  explicit PeriodicPoints(int side) : w(1.5 / side) {
    Space space;
    const auto box = Isph::Box<Dim>::periodicCube(0.0, 1.0);
    const auto x = Isph::makeLattice(space, box, Isph::uniformCounts<Dim>(side), 0.25, 3);
    n = static_cast<int>(x.extent(0));
    pts = Isph::appendPeriodicImages(space, Isph::ConstPointView<Dim, Mem>(x), n, box, w.radius());
    total = n + pts.numImages();
    list = Isph::buildNeighborList(space, Isph::ConstPointView<Dim, Mem>(pts.x), n, total, w.radius());
    nb = Isph::Neighborhood<Dim, Mem>(pts.x, list);
  }
};

}  // namespace IsphPerf
