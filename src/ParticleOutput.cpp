// SPDX-License-Identifier: BSD-3-Clause
#include "ParticleOutput.hpp"
#include <hdf5.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <sys/stat.h>

namespace Isph {

namespace {
void check(herr_t status, const char* what) {
  if (status < 0) throw std::runtime_error(std::string("HDF5: ") + what + " failed");
}

/// One collective write of this rank's rows [offset, offset + n) of a global [total, cols] dataset.
void writeDataset(hid_t file, const char* name, hid_t type, const void* data, long long offset, long long n, long long total, int cols) {
  const hsize_t gdims[2] = {static_cast<hsize_t>(total), static_cast<hsize_t>(cols)};
  const hsize_t start[2] = {static_cast<hsize_t>(offset), 0}, count[2] = {static_cast<hsize_t>(n), static_cast<hsize_t>(cols)};
  const int rank = cols > 1 ? 2 : 1;
  const hid_t fspace = H5Screate_simple(rank, gdims, nullptr);
  const hid_t dset = H5Dcreate2(file, name, type, fspace, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (dset < 0) throw std::runtime_error(std::string("HDF5: cannot create dataset ") + name);
  check(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr), "select");
  const hid_t mspace = H5Screate_simple(rank, count, nullptr);
  const hid_t xfer = H5Pcreate(H5P_DATASET_XFER);
  H5Pset_dxpl_mpio(xfer, H5FD_MPIO_COLLECTIVE);
  check(H5Dwrite(dset, type, mspace, fspace, xfer, data), name);
  H5Pclose(xfer);
  H5Sclose(mspace);
  H5Sclose(fspace);
  H5Dclose(dset);
}
} // namespace

void makeOutputDirectory(MPI_Comm comm, const std::string& dir) {
  int rank = 0, ok = 1;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0 && ::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) ok = 0;
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) throw std::runtime_error("cannot create output directory '" + dir + "': " + std::strerror(errno));
}

long long writeParticleFile(MPI_Comm comm, const std::string& path, const OutputFields& f, double time) {
  long long n = static_cast<long long>(f.p.size()), offset = 0, total = 0;
  MPI_Exscan(&n, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
  MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) offset = 0;  // MPI_Exscan leaves rank 0's result undefined
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL);
  const std::string tmp = path + ".tmp";  // complete files only: written aside, then renamed
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (file < 0) throw std::runtime_error("HDF5: cannot create '" + tmp + "'");
  writeDataset(file, "positions", H5T_NATIVE_DOUBLE, f.x.data(), offset, n, total, 3);
  writeDataset(file, "velocity", H5T_NATIVE_DOUBLE, f.u.data(), offset, n, total, 3);
  writeDataset(file, "pressure", H5T_NATIVE_DOUBLE, f.p.data(), offset, n, total, 1);
  writeDataset(file, "gid", H5T_NATIVE_LLONG, f.gid.data(), offset, n, total, 1);
  writeDataset(file, "rank", H5T_NATIVE_INT, f.rank.data(), offset, n, total, 1);
  const hid_t aspace = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(file, "Time", H5T_NATIVE_DOUBLE, aspace, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &time), "time attribute");
  H5Aclose(attr);
  H5Sclose(aspace);
  check(H5Fclose(file), "close");
  MPI_Barrier(comm);
  if (rank == 0 && std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
  MPI_Barrier(comm);
  return total;
}

void writeXdmf(const std::string& dir, const std::vector<std::pair<int, double>>& steps, const std::vector<long long>& counts) {
  auto grid = [&](std::ostream& o, int step, double time, long long n) {
    const std::string h5 = "particles_" + std::to_string(step) + ".h5";
    o << "    <Grid Name=\"step " << step << "\" GridType=\"Uniform\">\n"
      << "      <Time Value=\"" << time << "\"/>\n"
      << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
      << "      <Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
      << ":/positions</DataItem></Geometry>\n";
    const char* attrs[4][4] = {{"velocity", "Vector", " 3", "Float\" Precision=\"8"},
                               {"pressure", "Scalar", "", "Float\" Precision=\"8"},
                               {"gid", "Scalar", "", "Int\" Precision=\"8"},
                               {"rank", "Scalar", "", "Int\" Precision=\"4"}};
    for (const auto& a : attrs)
      o << "      <Attribute Name=\"" << a[0] << "\" AttributeType=\"" << a[1] << "\" Center=\"Node\"><DataItem Dimensions=\"" << n << a[2]
        << "\" NumberType=\"" << a[3] << "\" Format=\"HDF\">" << h5 << ":/" << a[0] << "</DataItem></Attribute>\n";
    o << "    </Grid>\n";
  };
  const auto& [step, time] = steps.back();
  {
    std::ofstream one(dir + "/particles_" + std::to_string(step) + ".xmf");
    one << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
    grid(one, step, time, counts.back());
    one << "  </Domain>\n</Xdmf>\n";
  }
  const std::string tmp = dir + "/particles.xmf.tmp";
  {
    std::ofstream all(tmp);
    all << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < steps.size(); ++k) grid(all, steps[k].first, steps[k].second, counts[k]);
    all << "  </Grid>\n  </Domain>\n</Xdmf>\n";
  }
  std::rename(tmp.c_str(), (dir + "/particles.xmf").c_str());
}

} // namespace Isph
