// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Electro-osmosis as a step piece (StepPhysics): whenever the geometry moves, the double
/// layer's potential psi by Newton's method on the Poisson-Boltzmann equation at the particles'
/// midpoint positions (the last step's psi the initial guess: one or two Newton steps once the
/// flow is under way), and in the predictor the applied field's force on its charge
/// (kernels/ElectricForce.hpp). Fixed particles solve once.
#include "Electrokinetics.hpp"
#include "PoissonBoltzmann.hpp"
#include "StepPhysics.hpp"
#include <kernels/ElectricForce.hpp>
#include <algorithm>

namespace Isph {

template <int Dim, class Kernel> class ElectrokineticForce : public StepPhysics<Dim, Kernel> {
public:
  ElectrokineticForce(MPI_Comm comm, const ElectrokineticSettings& s) : s_(s), pb_(comm, s.pb, s.solver) { MPI_Comm_size(comm, &ranks_); }

  const char* name() const override { return "electrokinetics"; }

  void rebuilt(const Discretization<Dim, Kernel>& disc, const Particles<Dim>& P) override {
    pb_.setColumns(disc.columns(), P);
    if (static_cast<int>(psi_.extent(0)) < P.capacity()) {
      Kokkos::resize(psi_, P.capacity());  // keeps the owned rows' psi: the next solve's initial guess
      wall_ = ScalarView<MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Electrokinetics::wall"), P.capacity());
    }
    if (ranks_ > 1) Kokkos::deep_copy(psi_, 0.0);  // a migration reorders the owned rows: Newton starts from zero
  }

  std::string geometry(const Discretization<Dim, Kernel>& disc, const Particles<Dim>& P, const MatrixPattern& pattern) override {
    wallPotential(ExecSpace(), P.size(), s_.wall, Kokkos::View<const int*, MemSpace>(P.kind), ConstPointView<Dim, MemSpace>(P.x),
                  ConstPointView<Dim, MemSpace>(P.normal), wall_);
    pb_.setPattern(pattern);
    last_ = pb_.solve(disc, P, wall_, psi_);
    ++solves_;
    newton_sum_ += last_.iterations;
    newton_max_ = std::max(newton_max_, last_.iterations);
    linear_sum_ += last_.linear_iterations;
    seconds_ += last_.seconds;
    return last_.failure.empty() ? "" : "the double layer's potential: " + last_.failure;
  }

  void addForce(int n_fluid, double dt, double density, const ColumnsView& rhs) const override {
    const PbModel& m = pb_.model();
    const Kokkos::Array<double, 3> E{{s_.field[0], s_.field[1], s_.field[2]}};
    addElectricForce(ExecSpace(), n_fluid, Dim, dt * s_.permittivity * m.kappa2 * s_.thermal_voltage / density, m, E, ConstScalarView<MemSpace>(psi_), rhs);
  }

  std::vector<std::pair<std::string, ConstScalarView<MemSpace>>> outputFields() const override { return {{"potential", psi_}}; }

  void report(YamlNode& e, MPI_Comm) const override {
    e["model"] = s_.pb.linear ? "debye_huckel" : "nonlinear";
    e["units"] = s_.si ? "si" : "thermal";
    e["debye_length"] = s_.pb.debye_length;
    e["thermal_voltage"] = s_.thermal_voltage;
    e["permittivity"] = s_.permittivity;
    e["zeta"]["lower"] = s_.zeta[0];
    e["zeta"]["upper"] = s_.zeta[1];
    YamlNode& n = e["newton"];
    n["solves"] = solves_;
    n["iterations_mean"] = solves_ ? static_cast<double>(newton_sum_) / solves_ : 0.0;
    n["iterations_max"] = newton_max_;
    n["linear_iterations_mean"] = solves_ ? static_cast<double>(linear_sum_) / solves_ : 0.0;
    n["last_residual_history"] = last_.residuals;
    n["seconds"] = seconds_;
  }

private:
  int ranks_ = 1;
  ElectrokineticSettings s_;
  PoissonBoltzmann<Dim, Kernel> pb_;
  ScalarView<MemSpace> psi_{"Isph::Electrokinetics::psi", 0}, wall_;
  NewtonStats last_;
  long long solves_ = 0, newton_sum_ = 0, linear_sum_ = 0;
  int newton_max_ = 0;
  double seconds_ = 0.0;
};

}  // namespace Isph
