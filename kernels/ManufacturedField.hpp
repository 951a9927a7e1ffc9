// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief The operators scene's manufactured field f = prod_d sin(k x_d) with its exact gradient,
/// and the squared errors of computed gradient, Laplacian, divergence of grad f and uncorrected
/// Laplacian against it (the Laplacian is -dim_k2 f, dim_k2 = Dim k^2).
#include "FieldSums.hpp"
#include "Types.hpp"

namespace Isph {

struct OperatorErrorFields {  // squared errors and norms
  double grad_e = 0, grad_n = 0, lap_e = 0, lap_n = 0, std_e = 0, div_e = 0;
};
using OperatorErrorSums = FieldSums<OperatorErrorFields>;

template <class ExecSpace, int Dim>
void manufacturedField(const ExecSpace& space, int n, double k, const ConstPointView<Dim, typename ExecSpace::memory_space>& x,
                       const ScalarView<typename ExecSpace::memory_space>& f, const PointView<Dim, typename ExecSpace::memory_space>& grad_f) {
  Kokkos::parallel_for(
      "Isph::ManufacturedField", Kokkos::RangePolicy<ExecSpace>(space, 0, n), KOKKOS_LAMBDA(int i) {
        double v = 1.0;
        for (int d = 0; d < Dim; ++d) v *= Kokkos::Experimental::sin(k * x(i, d));
        f(i) = v;
        for (int d = 0; d < Dim; ++d) {
          double g = k * Kokkos::Experimental::cos(k * x(i, d));
          for (int e = 0; e < Dim; ++e)
            if (e != d) g *= Kokkos::Experimental::sin(k * x(i, e));
          grad_f(i, d) = g;
        }
      });
}

template <class ExecSpace, int Dim>
OperatorErrorSums manufacturedErrors(const ExecSpace& space, int n, double dim_k2, const ConstScalarView<typename ExecSpace::memory_space>& f,
                                     const ConstPointView<Dim, typename ExecSpace::memory_space>& grad_f,
                                     const ConstPointView<Dim, typename ExecSpace::memory_space>& grad,
                                     const ConstScalarView<typename ExecSpace::memory_space>& lap, const ConstScalarView<typename ExecSpace::memory_space>& div,
                                     const ConstScalarView<typename ExecSpace::memory_space>& lap_std) {
  OperatorErrorSums out{};
  const double k2 = dim_k2;
  Kokkos::parallel_reduce(
      "Isph::ManufacturedField::errors", Kokkos::RangePolicy<ExecSpace>(space, 0, n),
      KOKKOS_LAMBDA(int i, OperatorErrorSums& a) {
        for (int d = 0; d < Dim; ++d) {
          a.grad_e += (grad(i, d) - grad_f(i, d)) * (grad(i, d) - grad_f(i, d));
          a.grad_n += grad_f(i, d) * grad_f(i, d);
        }
        const double l = -k2 * f(i);
        a.lap_e += (lap(i) - l) * (lap(i) - l);
        a.lap_n += l * l;
        a.std_e += (lap_std(i) - l) * (lap_std(i) - l);
        a.div_e += (div(i) - l) * (div(i) - l);
      },
      Kokkos::Sum<OperatorErrorSums>(out));
  return out;
}

}  // namespace Isph
