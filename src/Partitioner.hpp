// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Geometric partitioning of the owned particles with Zoltan2 (multi-jagged), giving
/// each particle its destination rank; migrate() then moves it. The partition's boxes are kept,
/// so that particles that drift out of their rank's box between repartitions can be sent to the
/// rank whose box they entered, by a kernel and without calling Zoltan2 again.
#include "Particles.hpp"
#include <mpi.h>
#include <string>
#include <vector>

namespace Isph {

struct PartitionOptions {
  std::string algorithm = "multijagged";  ///< or "rcb"
  double imbalance_tolerance = 1.05;
};

template <int Dim> class Partitioner {
public:
  explicit Partitioner(MPI_Comm comm, PartitionOptions options = {}) : comm_(comm), options_(std::move(options)) {}
  /// New partition (collective): the destination rank of every owned particle.
  Kokkos::View<int*, MemSpace> partition(const Particles<Dim>& P);
  /// The rank whose box holds each owned particle (nearest box if none does). Needs partition().
  Kokkos::View<int*, MemSpace> assign(const Particles<Dim>& P) const;
  bool hasBoxes() const { return boxes_.extent(0) > 0; }
  /// The boxes as ranks x 2 x Dim numbers (for checkpoints), and back.
  std::vector<double> boxes() const {
    auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), boxes_);
    return std::vector<double>(h.data(), h.data() + h.size());
  }
  void setBoxes(const std::vector<double>& b) {
    decltype(boxes_) v("Isph::Partition::boxes", b.size() / (2 * Dim));
    auto h = Kokkos::create_mirror_view(v);
    std::copy(b.begin(), b.end(), h.data());
    Kokkos::deep_copy(v, h);
    boxes_ = v;
  }

private:
  MPI_Comm comm_;
  PartitionOptions options_;
  Kokkos::View<double* [2][Dim], MemSpace> boxes_;  ///< per rank: lower and upper corner
};

/// One-shot form of Partitioner::partition().
template <int Dim> Kokkos::View<int*, MemSpace> partition(MPI_Comm comm, const Particles<Dim>& P, const PartitionOptions& options = {}) {
  return Partitioner<Dim>(comm, options).partition(P);
}

/// max over ranks of owned count / mean owned count (1 = perfect balance).
double loadImbalance(MPI_Comm comm, int n_owned);

}  // namespace Isph
