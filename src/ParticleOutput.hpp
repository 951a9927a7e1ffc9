// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Particle output for ParaView: one HDF5 file per output step written collectively with
/// parallel HDF5 (positions, velocity, pressure, gid, rank, kind; 2D padded to 3 components), an XDMF
/// file per step, and a temporal collection particles.xmf over all steps so far.
#include "Particles.hpp"
#include "RunState.hpp"
#include <algorithm>
#include <mpi.h>
#include <string>
#include <vector>

namespace Isph {

/// Host-side arrays of this rank's owned particles, 3 components per vector.
struct OutputFields {
  std::vector<double> x, u, p;
  std::vector<long long> gid;
  std::vector<int> rank, kind;                                     ///< kind: 0 fluid, 1 wall, 2 inflow, 3 outflow (src/Particles.hpp)
  std::vector<std::pair<std::string, std::vector<double>>> extra;  ///< physics pieces' scalars (e.g. potential, species)
};

/// A physics piece's scalar of every particle (owned first), by name.
using NamedField = std::pair<std::string, ConstScalarView<MemSpace>>;

/// Writes `fields` of every rank into `path` (collective); returns the global particle count.
/// (`step` for the tests' kill hook ISPH_TEST_KILL_IN_OUTPUT: the job dies halfway through that write.)
long long writeParticleFile(MPI_Comm comm, const std::string& path, const OutputFields& fields, double time, int step = -1);
/// particles_<step>.xmf and the collection particles.xmf (rank 0 only).
void writeXdmf(const std::string& dir, const std::vector<std::pair<int, double>>& steps, const std::vector<long long>& counts,
               const std::vector<std::string>& extra = {});
/// At a restart from `step` (rank 0): removes the particle files of later steps (written after
/// the checkpoint, before the run stopped) and half-written ones (*.tmp), and drops series
/// entries whose file is gone; rewrites particles.xmf for what is left.
void resumeSeries(const std::string& dir, int step, std::vector<std::pair<int, double>>& steps, std::vector<long long>& counts,
                  const std::vector<std::string>& extra = {});

template <int Dim> class ParticleOutput {
public:
  ParticleOutput(MPI_Comm comm, std::string dir);
  /// Output of the owned particles at this step (collective). Copies to the host: an output
  /// step is allowed to.
  void write(const Particles<Dim>& P, int step, double time, const std::vector<NamedField>& extra = {}) {
    const int n = P.n_owned;
    auto x = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.x);
    auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.u);
    auto p = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.p);
    auto g = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.gid);
    auto k = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), P.kind);
    OutputFields f;
    f.kind.assign(k.data(), k.data() + n);
    f.x.assign(3 * n, 0.0);
    f.u.assign(3 * n, 0.0);
    f.p.resize(n);
    f.gid.resize(n);
    f.rank.assign(n, rank_);
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < Dim; ++d) {
        f.x[3 * i + d] = x(i, d);
        f.u[3 * i + d] = u(i, d);
      }
      f.p[i] = p(i);
      f.gid[i] = g(i);
    }
    names_.clear();
    for (const auto& [name, view] : extra) {
      auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
      std::vector<double> v(n, 0.0);  // 0 before the piece has a value (the initial output)
      std::copy(h.data(), h.data() + std::min<std::size_t>(n, h.extent(0)), v.begin());
      f.extra.emplace_back(name, std::move(v));
      names_.push_back(name);
    }
    const long long total = writeParticleFile(comm_, dir_ + "/particles_" + std::to_string(step) + ".h5", f, time, step);
    steps_.emplace_back(step, time);
    counts_.push_back(total);
    if (rank_ == 0) writeXdmf(dir_, steps_, counts_, names_);
  }

  /// The series written so far (step, time, particles per file), for a checkpoint.
  void save(RunState& r) const {
    std::vector<double> v;
    for (std::size_t k = 0; k < steps_.size(); ++k) v.insert(v.end(), {double(steps_[k].first), steps_[k].second, double(counts_[k])});
    r.put("output.series", v);
  }
  /// A restarted run continues the series of the run it resumes (from `step`).
  void resume(const RunState& r, int step) {
    steps_.clear();
    counts_.clear();
    if (r.has("output.series")) {
      const auto& v = r.get("output.series");
      for (std::size_t k = 0; k + 2 < v.size(); k += 3)
        if (static_cast<int>(v[k]) <= step) {
          steps_.emplace_back(static_cast<int>(v[k]), v[k + 1]);
          counts_.push_back(static_cast<long long>(v[k + 2]));
        }
    }
    if (rank_ == 0) resumeSeries(dir_, step, steps_, counts_, names_);
  }

private:
  MPI_Comm comm_;
  std::string dir_;
  int rank_ = 0;
  std::vector<std::pair<int, double>> steps_;
  std::vector<long long> counts_;
  std::vector<std::string> names_;  ///< the extra fields' names (the same every step of a run)
};

void makeOutputDirectory(MPI_Comm comm, const std::string& dir);

template <int Dim> ParticleOutput<Dim>::ParticleOutput(MPI_Comm comm, std::string dir) : comm_(comm), dir_(std::move(dir)) {
  MPI_Comm_rank(comm, &rank_);
  makeOutputDirectory(comm, dir_);
}

}  // namespace Isph
