// SPDX-License-Identifier: BSD-3-Clause
#include "ScalarSystem.hpp"
#include "TrilinosSystem.hpp"
#include <Teuchos_DefaultMpiComm.hpp>

namespace Isph {

using namespace Trilinos;

struct ScalarSystem::Impl {
  Teuchos::RCP<const Teuchos::Comm<int>> tcomm;
  Maps maps;
  Teuchos::RCP<mv_t> coordinates;
  matrix_t::local_matrix_device_type::values_type storage;  ///< the matrix's values, with room: reused from pattern to pattern
  System system;
  Impl(MPI_Comm c, const std::string& name, const Teuchos::ParameterList& p) : tcomm(Teuchos::rcp(new Teuchos::MpiComm<int>(c))), system(name, p) {}
};

ScalarSystem::ScalarSystem(MPI_Comm comm, const std::string& name, const Teuchos::ParameterList& p) : impl_(std::make_unique<Impl>(comm, name, p)) {}
ScalarSystem::~ScalarSystem() = default;

void ScalarSystem::setColumns(const MatrixColumns& columns, const ColumnsView& coordinates) {
  Impl& I = *impl_;
  I.system.release();
  I.maps = makeMaps(columns, I.tcomm);
  I.coordinates = Teuchos::rcp(new mv_t(I.maps.row, coordinates.extent(1), false));
  copyIn(coordinates, *I.coordinates);
}

void ScalarSystem::setPattern(const MatrixPattern& pattern) {
  using values_t = matrix_t::local_matrix_device_type::values_type;
  Impl& I = *impl_;
  const size_t nnz = pattern.entries.extent(0);
  I.system.A = Teuchos::null;                               // the last matrix lets go of the storage first
  if (I.storage.extent(0) < nnz || I.system.holdsMatrix())  // a kept preconditioner holds the last matrix
    I.storage = values_t(Kokkos::view_alloc(Kokkos::WithoutInitializing, "Isph::ScalarSystem::values"), nnz + nnz / 16);
  I.system.setMatrix(makeGraph(pattern, I.maps), values_t(Kokkos::subview(I.storage, Kokkos::make_pair(size_t(0), nnz))));
}

Kokkos::View<double*, MemSpace> ScalarSystem::values() {
  matrix_t& A = *impl_->system.A;
  A.resumeFill();
  return A.getLocalMatrixDevice().values;
}

void ScalarSystem::filled() {
  Kokkos::fence();
  auto params = Teuchos::parameterList();
  params->set("No Nonlocal Changes", true);
  impl_->system.A->fillComplete(params);
  impl_->system.markNewMatrix();
}

SolveStats ScalarSystem::solve(const ColumnsView& b, const ColumnsView& x) {
  return impl_->system.solve(b, x, impl_->coordinates);
}

}  // namespace Isph
