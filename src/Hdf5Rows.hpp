// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Collective parallel-HDF5 I/O of per-particle arrays: each rank writes or reads its
/// block of rows [offset, offset + n) of a global [total, cols] dataset.
#include <hdf5.h>
#include <mpi.h>
#include <string>

namespace Isph::Hdf5 {

/// Throws std::runtime_error naming `what` when an HDF5 call failed.
void check(herr_t status, const std::string& what);
/// A [total] dataset when cols == 1, else [total, cols].
void writeRows(hid_t file, const char* name, hid_t type, const void* data, long long offset, long long n, long long total, int cols);
void readRows(hid_t file, const char* name, hid_t type, void* data, long long offset, long long n, int cols);
/// A file opened (or created) for collective access by every rank of comm.
hid_t createCollective(MPI_Comm comm, const std::string& path);
hid_t openCollective(MPI_Comm comm, const std::string& path);

}  // namespace Isph::Hdf5
