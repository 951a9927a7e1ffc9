// SPDX-License-Identifier: BSD-3-Clause
#include "ParticleOutput.hpp"
#include "Hdf5Rows.hpp"
#include "TestHooks.hpp"
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

namespace Isph {

using Hdf5::check;

void makeOutputDirectory(MPI_Comm comm, const std::string& dir) {
  int rank = 0, ok = 1;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0 && ::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) ok = 0;
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) throw std::runtime_error("cannot create output directory '" + dir + "': " + std::strerror(errno));
}

long long writeParticleFile(MPI_Comm comm, const std::string& path, const OutputFields& f, double time, int step) {
  long long n = static_cast<long long>(f.p.size()), offset = 0, total = 0;
  MPI_Exscan(&n, &offset, 1, MPI_LONG_LONG, MPI_SUM, comm);
  MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) offset = 0;              // MPI_Exscan leaves rank 0's result undefined
  const std::string tmp = path + ".tmp";  // complete files only: written aside, then renamed
  const hid_t file = Hdf5::createCollective(comm, tmp);
  Hdf5::writeRows(file, "positions", H5T_NATIVE_DOUBLE, f.x.data(), offset, n, total, 3);
  Hdf5::writeRows(file, "velocity", H5T_NATIVE_DOUBLE, f.u.data(), offset, n, total, 3);
  if (step >= 0) killIf(step == testKillStep("ISPH_TEST_KILL_IN_OUTPUT"));  // an output step: the lookup is allowed
  Hdf5::writeRows(file, "pressure", H5T_NATIVE_DOUBLE, f.p.data(), offset, n, total, 1);
  Hdf5::writeRows(file, "gid", H5T_NATIVE_LLONG, f.gid.data(), offset, n, total, 1);
  Hdf5::writeRows(file, "rank", H5T_NATIVE_INT, f.rank.data(), offset, n, total, 1);
  Hdf5::writeRows(file, "kind", H5T_NATIVE_INT, f.kind.data(), offset, n, total, 1);
  for (const auto& [name, values] : f.extra) Hdf5::writeRows(file, name.c_str(), H5T_NATIVE_DOUBLE, values.data(), offset, n, total, 1);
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

void resumeSeries(const std::string& dir, int step, std::vector<std::pair<int, double>>& steps, std::vector<long long>& counts,
                  const std::vector<std::string>& extra) {
  if (DIR* d = ::opendir(dir.c_str())) {
    std::vector<std::string> doomed;
    while (const dirent* e = ::readdir(d)) {
      const std::string name = e->d_name;
      int n = -1;
      char ext[8] = {};
      if (std::sscanf(name.c_str(), "particles_%d.%7s", &n, ext) == 2 && n >= 0) {
        const std::string rest = name.substr(name.find('.') + 1);
        const bool tmp = rest.size() > 4 && rest.compare(rest.size() - 4, 4, ".tmp") == 0;
        if (tmp || (n > step && (rest == "h5" || rest == "xmf"))) doomed.push_back(dir + "/" + name);
      }
    }
    ::closedir(d);
    for (const auto& f : doomed) std::remove(f.c_str());
  }
  std::vector<std::pair<int, double>> kept_steps;
  std::vector<long long> kept_counts;
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (::access((dir + "/particles_" + std::to_string(steps[k].first) + ".h5").c_str(), R_OK) == 0) {
      kept_steps.push_back(steps[k]);
      kept_counts.push_back(counts[k]);
    }
  steps = kept_steps;
  counts = kept_counts;
  if (!steps.empty()) writeXdmf(dir, steps, counts, extra);
}

void writeXdmf(const std::string& dir, const std::vector<std::pair<int, double>>& steps, const std::vector<long long>& counts,
               const std::vector<std::string>& extra) {
  auto grid = [&](std::ostream& o, int step, double time, long long n) {
    const std::string h5 = "particles_" + std::to_string(step) + ".h5";
    o << "    <Grid Name=\"step " << step << "\" GridType=\"Uniform\">\n"
      << "      <Time Value=\"" << time << "\"/>\n"
      << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
      << "      <Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
      << ":/positions</DataItem></Geometry>\n";
    const char* attrs[5][4] = {{"velocity", "Vector", " 3", "Float\" Precision=\"8"},
                               {"pressure", "Scalar", "", "Float\" Precision=\"8"},
                               {"gid", "Scalar", "", "Int\" Precision=\"8"},
                               {"rank", "Scalar", "", "Int\" Precision=\"4"},
                               {"kind", "Scalar", "", "Int\" Precision=\"4"}};
    for (const auto& a : attrs)
      o << "      <Attribute Name=\"" << a[0] << "\" AttributeType=\"" << a[1] << "\" Center=\"Node\"><DataItem Dimensions=\"" << n << a[2]
        << "\" NumberType=\"" << a[3] << "\" Format=\"HDF\">" << h5 << ":/" << a[0] << "</DataItem></Attribute>\n";
    for (const auto& name : extra)
      o << "      <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Node\"><DataItem Dimensions=\"" << n
        << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/" << name << "</DataItem></Attribute>\n";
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

}  // namespace Isph
