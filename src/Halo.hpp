// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Ghost (halo) particles: every particle of any rank, periodic images included, within
/// the cutoff of an owned particle, and no others (a search over the candidates decides what is
/// needed); refreshed by update() with no allocation.
///
/// Ghosts follow the owned particles in (owner rank, global id, image) order, so the solver can
/// build an Aztec-ordered column map from owner and gid without a directory lookup. A periodic
/// image of an owned particle is a ghost owned by this rank.
#include "ExchangePlan.hpp"
#include "Particles.hpp"
#include <kernels/Box.hpp>
#include <kernels/HaloSelect.hpp>
#include <kernels/NeighborList.hpp>
#include <limits>
#include <vector>

namespace Isph {

template <int Dim> class Halo {
public:
  Halo(MPI_Comm comm, const Box<Dim>& box) : comm_(comm), box_(box) {
    MPI_Comm_rank(comm, &rank_);
    MPI_Comm_size(comm, &nranks_);
  }

  /// Collective. Replaces P's ghosts: every particle image within `cutoff` (kernel support +
  /// skin) of an owned particle.
  void build(Particles<Dim>& P, double cutoff);

  /// Owned values to ghosts, for a field with one value per particle.
  void update(const ScalarView<MemSpace>& f) const;
  /// Owned values to ghosts, for a field with Dim values per particle; positions get their shift.
  void update(const PointView<Dim, MemSpace>& f, bool is_position = false) const;

  int rank() const { return rank_; }
  int numGhosts() const { return plan_.numRecv(); }
  int numSent() const { return plan_.numSend(); }
  /// Periodic image code (Box::shiftComponent) of each ghost.
  Kokkos::View<const int*, MemSpace> ghostShift() const { return recv_shift_; }
  const ExchangePlan& plan() const { return plan_; }

private:
  struct GhostRecord {
    double x[Dim];
    GO gid;
    int kind;
    int shift;
  };
  MPI_Comm comm_;
  Box<Dim> box_;
  int rank_ = 0, nranks_ = 1, n_owned_ = 0;
  ExchangePlan plan_;
  Kokkos::View<int*, MemSpace> send_index_, send_shift_, recv_shift_;
  Kokkos::View<double*, MemSpace> send_buf_, recv_buf_;  ///< Dim doubles per item, allocated by build()
};

// ---------------------------------------------------------------------------------------------

template <int Dim> void Halo<Dim>::build(Particles<Dim>& P, double cutoff) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  const ExecSpace space;
  const int n = P.n_owned;
  n_owned_ = n;
  P.n_ghost = 0;

  // 1. every rank's bounding box of owned particles
  std::vector<double> boxes(2 * Dim * nranks_);
  {
    double mine[2 * Dim];
    for (int d = 0; d < Dim; ++d) {
      double lo = std::numeric_limits<double>::max(), hi = -std::numeric_limits<double>::max();
      const auto x = P.x;
      Kokkos::parallel_reduce(
          "Isph::Halo::bounds", Policy(0, n), KOKKOS_LAMBDA(int i, double& m) { m = x(i, d) < m ? x(i, d) : m; }, Kokkos::Min<double>(lo));
      Kokkos::parallel_reduce(
          "Isph::Halo::bounds", Policy(0, n), KOKKOS_LAMBDA(int i, double& m) { m = x(i, d) > m ? x(i, d) : m; }, Kokkos::Max<double>(hi));
      mine[d] = lo;
      mine[Dim + d] = hi;
    }
    MPI_Allgather(mine, 2 * Dim, MPI_DOUBLE, boxes.data(), 2 * Dim, MPI_DOUBLE, comm_);
  }
  const double* my = &boxes[2 * Dim * rank_];

  // 2. candidates per destination: owned points (and images) within the cutoff of its box
  std::vector<HaloSelection<MemSpace>> selections(nranks_);
  std::vector<int> send_count(nranks_, 0);
  for (int q = 0; q < nranks_; ++q) {
    const double* b = &boxes[2 * Dim * q];
    if (n == 0 || b[0] > b[Dim]) continue;  // nothing to send, or q owns nothing
    // cheap box-box test over all images before touching particles
    bool near = false;
    for (int s = 0; s < Box<Dim>::numShifts() && !near; ++s) {
      if (!box_.shiftAllowed(s) || (q == rank_ && s == Box<Dim>::zeroShift())) continue;
      double d2 = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double sh = Box<Dim>::shiftComponent(s, d) * box_.length(d);
        const double gap = std::max({0.0, b[d] - (my[Dim + d] + sh), (my[d] + sh) - b[Dim + d]});
        d2 += gap * gap;
      }
      near = d2 < cutoff * cutoff;
    }
    if (!near) continue;
    Kokkos::Array<double, Dim> lo, hi;
    for (int d = 0; d < Dim; ++d) {
      lo[d] = b[d];
      hi[d] = b[Dim + d];
    }
    selections[q] = selectHalo(space, ConstPointView<Dim, MemSpace>(P.x), n, box_, lo, hi, cutoff, q != rank_);
    send_count[q] = selections[q].count;
  }
  int total_send = 0;
  for (int q = 0; q < nranks_; ++q) total_send += send_count[q];
  Kokkos::View<int*, MemSpace> cand_index(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::candIndex"), total_send);
  Kokkos::View<int*, MemSpace> cand_shift(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::candShift"), total_send);
  for (int q = 0, off = 0; q < nranks_; off += send_count[q], ++q) {
    if (send_count[q] == 0) continue;
    const auto si = selections[q].index, ss = selections[q].shift;
    Kokkos::parallel_for(
        "Isph::Halo::gather", Policy(0, send_count[q]), KOKKOS_LAMBDA(int k) {
          cand_index(off + k) = si(k);
          cand_shift(off + k) = ss(k);
        });
  }

  // 3. send the candidates (shifted positions, ids) and append them after the owned particles
  const ExchangePlan cand_plan(comm_, send_count);
  const int m = cand_plan.numRecv();
  Kokkos::View<GhostRecord*, MemSpace> out(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::candOut"), total_send);
  Kokkos::View<GhostRecord*, MemSpace> in(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::candIn"), m);
  {
    const auto x = P.x;
    const auto gid = P.gid;
    const auto kind = P.kind;
    const Box<Dim> box = box_;
    Kokkos::parallel_for(
        "Isph::Halo::packCandidates", Policy(0, total_send), KOKKOS_LAMBDA(int k) {
          const int i = cand_index(k), s = cand_shift(k);
          for (int d = 0; d < Dim; ++d) out(k).x[d] = box.shifted(x(i, d), s, d);
          out(k).gid = gid(i);
          out(k).kind = kind(i);
          out(k).shift = s;
        });
    Kokkos::fence();
  }
  cand_plan.forward(out.data(), in.data(), sizeof(GhostRecord));
  P.reserve(n + m);
  {
    Kokkos::View<int*, MemSpace> from(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::candOwner"), m);
    const auto& ranks = cand_plan.recvRanks();
    const auto& offs = cand_plan.recvOffsets();
    for (std::size_t r = 0; r < ranks.size(); ++r) Kokkos::deep_copy(Kokkos::subview(from, Kokkos::make_pair(offs[r], offs[r + 1])), ranks[r]);
    const auto x = P.x;
    const auto gid = P.gid;
    const auto kind = P.kind, owner = P.owner;
    Kokkos::parallel_for(
        "Isph::Halo::appendCandidates", Policy(0, m), KOKKOS_LAMBDA(int k) {
          for (int d = 0; d < Dim; ++d) x(n + k, d) = in(k).x[d];
          gid(n + k) = in(k).gid;
          kind(n + k) = in(k).kind;
          owner(n + k) = from(k);
        });
  }

  // 4. a search decides which candidates are needed; tell their senders
  Kokkos::View<int*, MemSpace> used("Isph::Halo::used", m + 1);
  {
    CellList<Dim, MemSpace> cells;
    markNeighbors(space, ConstPointView<Dim, MemSpace>(P.x), n, n + m, cutoff, cells, used);
  }
  Kokkos::View<int*, MemSpace> keep(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::keep"), total_send);
  Kokkos::fence();
  cand_plan.backward(used.data(), keep.data(), sizeof(int));

  // 5. compact both sides, preserving order: (owner, gid, image) on the receiving side
  int kept = 0;
  Kokkos::View<int*, MemSpace> new_pos(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::newPos"), m + 1);
  Kokkos::parallel_scan(
      "Isph::Halo::compactScan", Policy(0, m + 1),
      KOKKOS_LAMBDA(int k, int& sum, bool final) {
        const int c = k < m && used(k) > 0 ? 1 : 0;
        if (final) new_pos(k) = sum;
        sum += c;
      },
      kept);
  {
    Kokkos::View<GhostRecord*, MemSpace> tmp(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::compact"), kept);
    Kokkos::View<int*, MemSpace> tmp_owner(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::compactOwner"), kept);
    recv_shift_ = Kokkos::View<int*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::ghostShift"), kept);
    const auto shift = recv_shift_;
    const auto x = P.x;
    const auto gid = P.gid;
    const auto kind = P.kind, owner = P.owner;
    Kokkos::parallel_for(
        "Isph::Halo::compactCopy", Policy(0, m), KOKKOS_LAMBDA(int k) {
          if (used(k) == 0) return;
          tmp(new_pos(k)) = in(k);
          tmp_owner(new_pos(k)) = owner(n + k);
        });
    Kokkos::parallel_for(
        "Isph::Halo::compactStore", Policy(0, kept), KOKKOS_LAMBDA(int k) {
          for (int d = 0; d < Dim; ++d) x(n + k, d) = tmp(k).x[d];
          gid(n + k) = tmp(k).gid;
          kind(n + k) = tmp(k).kind;
          owner(n + k) = tmp_owner(k);
          shift(k) = tmp(k).shift;
        });
  }
  // the sender keeps what its receivers used, per destination
  auto keep_host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), keep);
  std::vector<int> kept_count(nranks_, 0);
  {
    const auto& ranks = cand_plan.sendRanks();
    const auto& offs = cand_plan.sendOffsets();
    for (std::size_t r = 0; r < ranks.size(); ++r)
      for (int k = offs[r]; k < offs[r + 1]; ++k) kept_count[ranks[r]] += keep_host(k) > 0 ? 1 : 0;
  }
  int total_kept = 0;
  Kokkos::View<int*, MemSpace> keep_pos(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::keepPos"), total_send + 1);
  Kokkos::parallel_scan(
      "Isph::Halo::keepScan", Policy(0, total_send + 1),
      KOKKOS_LAMBDA(int k, int& sum, bool final) {
        const int c = k < total_send && keep(k) > 0 ? 1 : 0;
        if (final) keep_pos(k) = sum;
        sum += c;
      },
      total_kept);
  send_index_ = Kokkos::View<int*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::sendIndex"), total_kept);
  send_shift_ = Kokkos::View<int*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::sendShift"), total_kept);
  {
    const auto si = send_index_, ss = send_shift_;
    Kokkos::parallel_for(
        "Isph::Halo::keepCopy", Policy(0, total_send), KOKKOS_LAMBDA(int k) {
          if (keep(k) == 0) return;
          si(keep_pos(k)) = cand_index(k);
          ss(keep_pos(k)) = cand_shift(k);
        });
  }
  plan_ = ExchangePlan(comm_, kept_count);
  if (plan_.numRecv() != kept) throw std::logic_error("Isph::Halo: senders and receivers disagree on the ghosts kept");
  P.n_ghost = kept;
  send_buf_ = Kokkos::View<double*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::sendBuf"), std::size_t(Dim) * total_kept);
  recv_buf_ = Kokkos::View<double*, MemSpace>(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::Halo::recvBuf"), std::size_t(Dim) * kept);
  Kokkos::fence();
}

template <int Dim> void Halo<Dim>::update(const PointView<Dim, MemSpace>& f, bool is_position) const {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  const int n = n_owned_;
  const auto si = send_index_, ss = send_shift_;
  const auto sb = send_buf_, rb = recv_buf_;
  const Box<Dim> box = box_;
  Kokkos::parallel_for(
      "Isph::Halo::packVector", Policy(0, plan_.numSend()), KOKKOS_LAMBDA(int k) {
        for (int d = 0; d < Dim; ++d) sb(Dim * k + d) = is_position ? box.shifted(f(si(k), d), ss(k), d) : f(si(k), d);
      });
  Kokkos::fence();
  plan_.forward(sb.data(), rb.data(), Dim * sizeof(double));
  Kokkos::parallel_for(
      "Isph::Halo::unpackVector", Policy(0, plan_.numRecv()), KOKKOS_LAMBDA(int k) {
        for (int d = 0; d < Dim; ++d) f(n + k, d) = rb(Dim * k + d);
      });
  Kokkos::fence();
}

template <int Dim> void Halo<Dim>::update(const ScalarView<MemSpace>& f) const {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  const int n = n_owned_;
  const auto si = send_index_;
  const auto sb = send_buf_, rb = recv_buf_;
  Kokkos::parallel_for(
      "Isph::Halo::packScalar", Policy(0, plan_.numSend()), KOKKOS_LAMBDA(int k) { sb(k) = f(si(k)); });
  Kokkos::fence();
  plan_.forward(sb.data(), rb.data(), sizeof(double));
  Kokkos::parallel_for(
      "Isph::Halo::unpackScalar", Policy(0, plan_.numRecv()), KOKKOS_LAMBDA(int k) { f(n + k) = rb(k); });
  Kokkos::fence();
}

}  // namespace Isph
