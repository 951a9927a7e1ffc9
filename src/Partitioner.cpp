// SPDX-License-Identifier: BSD-3-Clause
#include "Partitioner.hpp"
#include <Teuchos_DefaultMpiComm.hpp>
#include <Zoltan2_BasicVectorAdapter.hpp>
#include <Zoltan2_PartitioningProblem.hpp>
#include <Zoltan2_PartitioningSolution.hpp>

namespace Isph {

template <int Dim> Kokkos::View<int*, MemSpace> partition(MPI_Comm comm, const Particles<Dim>& P, const PartitionOptions& options) {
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
  const auto tcomm = Teuchos::rcp(new Teuchos::MpiComm<int>(comm));
  Zoltan2::PartitioningProblem<Adapter> problem(&adapter, &params, tcomm);
  problem.solve();
  const auto* parts = problem.getSolution().getPartListView();
  auto dest_host = Kokkos::create_mirror_view(dest);
  for (int i = 0; i < n; ++i) dest_host(i) = static_cast<int>(parts[i]);
  Kokkos::deep_copy(dest, dest_host);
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

template Kokkos::View<int*, MemSpace> partition<2>(MPI_Comm, const Particles<2>&, const PartitionOptions&);
template Kokkos::View<int*, MemSpace> partition<3>(MPI_Comm, const Particles<3>&, const PartitionOptions&);

} // namespace Isph
