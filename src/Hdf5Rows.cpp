// SPDX-License-Identifier: BSD-3-Clause
#include "Hdf5Rows.hpp"
#include <stdexcept>

namespace Isph::Hdf5 {

namespace {
hid_t collectiveTransfer() {
  const hid_t xfer = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(xfer, H5FD_MPIO_COLLECTIVE);
  return xfer;
}
hid_t collectiveAccess(MPI_Comm comm) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  return fapl;
}
}  // namespace

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: " + what + " failed");
}

void writeRows(hid_t file, const char* name, hid_t type, const void* data, long long offset, long long n, long long total, int cols) {
  const hsize_t g[2] = {static_cast<hsize_t>(total), static_cast<hsize_t>(cols)};
  const hsize_t start[2] = {static_cast<hsize_t>(offset), 0}, count[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(cols)};
  const int rank = cols > 1 ? 2 : 1;
  const hid_t fs = H5Screate_simple(rank, g, nullptr);
  const hid_t ds = H5Dcreate2(file, name, type, fs, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (ds < 0) throw std::runtime_error(std::string("HDF5: cannot create dataset ") + name);
  check(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr), name);
  const hid_t ms = H5Screate_simple(rank, count, nullptr);
  const hid_t x = collectiveTransfer();
  check(H5Dwrite(ds, type, ms, fs, x, data), std::string("write ") + name);
  H5Pclose(x);
  H5Sclose(ms);
  H5Sclose(fs);
  H5Dclose(ds);
}

void readRows(hid_t file, const char* name, hid_t type, void* data, long long offset, long long n, int cols) {
  const hid_t ds = H5Dopen2(file, name, H5P_DEFAULT);
  if (ds < 0) throw std::runtime_error(std::string("no dataset ") + name);
  const hid_t fs = H5Dget_space(ds);
  const int rank = H5Sget_simple_extent_ndims(fs);
  const hsize_t start[2] = {static_cast<hsize_t>(offset), 0}, count[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(cols)};
  check(H5Sselect_hyperslab(fs, H5S_SELECT_SET, start, nullptr, count, nullptr), name);
  const hid_t ms = H5Screate_simple(rank, count, nullptr);
  const hid_t x = collectiveTransfer();
  check(H5Dread(ds, type, ms, fs, x, data), std::string("read ") + name);
  H5Pclose(x);
  H5Sclose(ms);
  H5Sclose(fs);
  H5Dclose(ds);
}

hid_t createCollective(MPI_Comm comm, const std::string& path) {
  const hid_t fapl = collectiveAccess(comm);
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) throw std::runtime_error("cannot create '" + path + "'");
  return file;
}

hid_t openCollective(MPI_Comm comm, const std::string& path) {
  const hid_t fapl = collectiveAccess(comm);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl);
  H5Pclose(fapl);
  if (file < 0) throw std::runtime_error("'" + path + "' is not a readable HDF5 file");
  return file;
}

}  // namespace Isph::Hdf5
