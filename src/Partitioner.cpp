// SPDX-License-Identifier: BSD-3-Clause
#include "Partitioner.hpp"
#include <stdexcept>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Zoltan2_BasicVectorAdapter.hpp>
#include <Zoltan2_PartitioningProblem.hpp>
#include <Zoltan2_PartitioningSolution.hpp>

namespace Isph {

template <int Dim> Kokkos::View<int*, MemSpace> Partitioner<Dim>::partition(const Particles<Dim>& P) {
  MPI_Comm comm = comm_;
  const PartitionOptions& options = options_;
  int nranks = 0;
  MPI_Comm_size(comm, &nranks);
  const int n = P.n_owned;
  Kokkos::View<int*, MemSpace> dest("Isph::Partition::dest", n);
  // Zoltan2 reads coordinates and ids on the host: a copy at repartition time only
  auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(P.x, Kokkos::make_pair(0, n), Kokkos::ALL()));
  auto gid = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), Kokkos::subview(P.gid, Kokkos::make_pair(0, n)));
  std::vector<double> coords(static_cast<std::size_t>(n) * Dim);  // one contiguous array per direction
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < Dim; ++d) coords[static_cast<std::size_t>(d) * n + i] = x(i, d);
  std::vector<const double*> entries(Dim);
  std::vector<int> strides(Dim, 1);
  for (int d = 0; d < Dim; ++d) entries[d] = coords.data() + static_cast<std::size_t>(d) * n;
  std::vector<const double*> weights;
  std::vector<int> weight_strides;

  using Adapter = Zoltan2::BasicVectorAdapter<Zoltan2::BasicUserTypes<double, int, GO>>;
  Adapter adapter(n, gid.data(), entries, strides, weights, weight_strides);
  Teuchos::ParameterList params("Isph::Zoltan2");
  params.set("algorithm", options.algorithm);
  params.set("imbalance_tolerance", options.imbalance_tolerance);
  params.set("num_global_parts", nranks);
  params.set("partitioning_approach", std::string("partition"));
  if (options.algorithm == "multijagged") params.set("mj_keep_part_boxes", true);
  const auto tcomm = Teuchos::rcp(new Teuchos::MpiComm<int>(comm));
  Zoltan2::PartitioningProblem<Adapter> problem(&adapter, &params, tcomm);
  problem.solve();
  const auto* parts = problem.getSolution().getPartListView();
  auto dest_host = Kokkos::create_mirror_view(dest);
  for (int i = 0; i < n; ++i) dest_host(i) = static_cast<int>(parts[i]);
  Kokkos::deep_copy(dest, dest_host);
  // keep the parts' boxes (multi-jagged gives them; other algorithms leave assign() unavailable)
  boxes_ = decltype(boxes_)();
  if (options.algorithm == "multijagged") {
    const auto boxes = problem.getSolution().getPartBoxesView();
    decltype(boxes_) b("Isph::Partition::boxes", nranks);
    auto hb = Kokkos::create_mirror_view(b);
    for (const auto& box : boxes) {
      const int q = static_cast<int>(box.getpId());
      for (int d = 0; d < Dim; ++d) {
        hb(q, 0, d) = box.getlmins()[d];
        hb(q, 1, d) = box.getlmaxs()[d];
      }
    }
    Kokkos::deep_copy(b, hb);
    boxes_ = b;
  }
  return dest;
}

template <int Dim> Kokkos::View<int*, MemSpace> Partitioner<Dim>::assign(const Particles<Dim>& P) const {
  if (!hasBoxes()) throw std::logic_error("Isph::Partitioner::assign needs a multi-jagged partition first");
  const int n = P.n_owned, nranks = static_cast<int>(boxes_.extent(0));
  Kokkos::View<int*, MemSpace> dest(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Partition::assign"), n);
  const auto x = P.x;
  const auto boxes = boxes_;
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  Kokkos::parallel_for(
      "Isph::Partition::assign", Kokkos::RangePolicy<ExecSpace>(0, n), KOKKOS_LAMBDA(int i) {
        int best = rank;
        double best_d2 = 1e300;
        for (int k = 0; k < nranks && best_d2 > 0.0; ++k) {
          const int q = (rank + k) % nranks;  // own box first: most particles stay
          double d2 = 0.0;
          for (int d = 0; d < Dim; ++d) {
            const double lo = boxes(q, 0, d), hi = boxes(q, 1, d), v = x(i, d);
            const double e = v < lo ? lo - v : (v > hi ? v - hi : 0.0);
            d2 += e * e;
          }
          if (d2 < best_d2) {
            best_d2 = d2;
            best = q;
          }
        }
        dest(i) = best;
      });
  return dest;
}

double loadImbalance(MPI_Comm comm, int n_owned) {
  long long local = n_owned, total = 0, most = 0;
  int nranks = 1;
  MPI_Comm_size(comm, &nranks);
  MPI_Allreduce(&local, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  MPI_Allreduce(&local, &most, 1, MPI_LONG_LONG, MPI_MAX, comm);
  return total > 0 ? static_cast<double>(most) * nranks / static_cast<double>(total) : 1.0;
}

template class Partitioner<2>;
template class Partitioner<3>;

}  // namespace Isph
