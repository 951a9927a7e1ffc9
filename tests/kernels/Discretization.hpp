// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Test fixture: a perturbed lattice in a periodic box with its images, neighbour list,
/// volumes and correction tensors, built with the kernels under test on one execution space.
#include "Spaces.hpp"
#include <kernels/CorrectedDivergence.hpp>
#include <kernels/CorrectedGradient.hpp>
#include <kernels/CorrectedLaplacian.hpp>
#include <kernels/GradientCorrection.hpp>
#include <kernels/LaplacianCorrection.hpp>
#include <kernels/Lattice.hpp>
#include <kernels/PeriodicImages.hpp>
#include <kernels/StandardDivergence.hpp>
#include <kernels/StandardGradient.hpp>
#include <kernels/StandardLaplacian.hpp>
#include <kernels/Volume.hpp>
#include <kernels/WendlandC2.hpp>
#include <array>
#include <functional>

namespace IsphTest {

template <class Space, int Dim> struct Discretization {
  using Mem = typename Space::memory_space;
  Isph::WendlandC2<Dim> w{1.0};
  Isph::WithImages<Dim, Mem> points;
  Isph::NeighborList<Mem> list;
  Isph::Neighborhood<Dim, Mem> nb;
  Isph::ScalarView<Mem> volume;
  Isph::TensorView<Dim, Mem> G, L;
  int n = 0;      ///< rows (the lattice points)
  int total = 0;  ///< rows and images

  /// Unit periodic box, m points per side, perturbation chi spacings, h = h_over_dx spacings.
  Discretization(int m, double chi, double h_over_dx = 1.5, std::uint64_t seed = 11) {
    Space space;
    const auto box = Isph::Box<Dim>::periodicCube(0.0, 1.0);
    const auto cells = Isph::uniformCounts<Dim>(m);
    w = Isph::WendlandC2<Dim>(h_over_dx / m);
    auto x = Isph::makeLattice(space, box, cells, chi, seed);
    n = static_cast<int>(x.extent(0));
    points = Isph::appendPeriodicImages(space, Isph::ConstPointView<Dim, Mem>(x), n, box, w.radius());
    total = n + points.numImages();
    list = Isph::buildNeighborList(space, Isph::ConstPointView<Dim, Mem>(points.x), n, total, w.radius());
    nb = Isph::Neighborhood<Dim, Mem>(points.x, list);
    volume = Isph::ScalarView<Mem>("Isph::Test::V", total);
    G = Isph::TensorView<Dim, Mem>("Isph::Test::G", n);
    L = Isph::TensorView<Dim, Mem>("Isph::Test::L", n);
    Isph::computeVolumes(space, nb, w, volume);
    Isph::copyToImages(space, points.source, n, volume);
    Isph::computeGradientCorrection(space, nb, w, Isph::ConstScalarView<Mem>(volume), G);
    Isph::computeLaplacianCorrection(space, nb, w, Isph::ConstScalarView<Mem>(volume), Isph::ConstTensorView<Dim, Mem>(G), L);
  }

  /// A scalar field evaluated at every point, images at their own (shifted) positions.
  Isph::ScalarView<Mem> field(const std::function<double(const std::array<double, Dim>&)>& f) const {
    Isph::ScalarView<Mem> v("Isph::Test::f", total);
    auto h = Kokkos::create_mirror_view(v);
    auto x = toHost(points.x);
    for (int i = 0; i < total; ++i) {
      std::array<double, Dim> p;
      for (int d = 0; d < Dim; ++d) p[d] = x(i, d);
      h(i) = f(p);
    }
    Kokkos::deep_copy(v, h);
    return v;
  }
  auto hostPositions() const { return toHost(points.x); }

  Isph::ConstScalarView<Mem> V() const { return volume; }
  Isph::ConstTensorView<Dim, Mem> cG() const { return G; }
  Isph::ConstTensorView<Dim, Mem> cL() const { return L; }

  Isph::PointView<Dim, Mem> gradient(const Isph::ScalarView<Mem>& f, bool corrected = true) const {
    Isph::PointView<Dim, Mem> g("Isph::Test::grad", n);
    if (corrected)
      Isph::correctedGradient(Space(), nb, w, V(), cG(), Isph::ConstScalarView<Mem>(f), g);
    else
      Isph::standardGradient(Space(), nb, w, V(), Isph::ConstScalarView<Mem>(f), g);
    return g;
  }
  Isph::ScalarView<Mem> laplacian(const Isph::ScalarView<Mem>& f, bool corrected = true) const {
    Isph::ScalarView<Mem> l("Isph::Test::lap", n);
    if (corrected)
      Isph::correctedLaplacian(Space(), nb, w, V(), cG(), cL(), Isph::ConstScalarView<Mem>(f), l);
    else
      Isph::standardLaplacian(Space(), nb, w, V(), Isph::ConstScalarView<Mem>(f), l);
    return l;
  }
  Isph::ScalarView<Mem> coefficients() const {
    Isph::ScalarView<Mem> a("Isph::Test::coeff", list.numPairs());
    Isph::laplacianCoefficients(Space(), nb, w, V(), cG(), cL(), a);
    return a;
  }
};

}  // namespace IsphTest
