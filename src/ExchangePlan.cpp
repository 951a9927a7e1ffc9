// SPDX-License-Identifier: BSD-3-Clause
#include "ExchangePlan.hpp"
#include <stdexcept>
#include <string>

namespace Isph {

ExchangePlan::ExchangePlan(MPI_Comm comm, const std::vector<int>& send_count) : comm_(comm) {
  int size = 0;
  MPI_Comm_size(comm, &size);
  if (static_cast<int>(send_count.size()) != size) throw std::logic_error("ExchangePlan: one count per rank expected");
  std::vector<int> recv_count(size);
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, comm);
  for (int q = 0; q < size; ++q) {
    if (send_count[q] > 0) {
      send_rank_.push_back(q);
      send_offset_.push_back(send_offset_.back() + send_count[q]);
    }
    if (recv_count[q] > 0) {
      recv_rank_.push_back(q);
      recv_offset_.push_back(recv_offset_.back() + recv_count[q]);
    }
  }
  total_send_ = send_offset_.back();
  total_recv_ = recv_offset_.back();
  requests_.resize(send_rank_.size() + recv_rank_.size());
}

void ExchangePlan::forward(const void* send, void* recv, std::size_t item_bytes) const {
  run(send, send_rank_, send_offset_, recv, recv_rank_, recv_offset_, item_bytes);
}

void ExchangePlan::backward(const void* recv_shaped, void* send_shaped, std::size_t item_bytes) const {
  run(recv_shaped, recv_rank_, recv_offset_, send_shaped, send_rank_, send_offset_, item_bytes);
}

void ExchangePlan::run(const void* out, const std::vector<int>& out_rank, const std::vector<int>& out_offset, void* in, const std::vector<int>& in_rank,
                       const std::vector<int>& in_offset, std::size_t item_bytes) const {
  constexpr int tag = 7301;
  const auto bytes = [&](int items) {
    const std::size_t b = static_cast<std::size_t>(items) * item_bytes;
    if (b > static_cast<std::size_t>(INT32_MAX)) throw std::overflow_error("ExchangePlan: message over 2 GiB (" + std::to_string(b) + " bytes)");
    return static_cast<int>(b);
  };
  std::size_t r = 0;
  for (std::size_t k = 0; k < in_rank.size(); ++k)
    MPI_Irecv(static_cast<char*>(in) + in_offset[k] * item_bytes, bytes(in_offset[k + 1] - in_offset[k]), MPI_BYTE, in_rank[k], tag, comm_, &requests_[r++]);
  for (std::size_t k = 0; k < out_rank.size(); ++k)
    MPI_Isend(static_cast<const char*>(out) + out_offset[k] * item_bytes, bytes(out_offset[k + 1] - out_offset[k]), MPI_BYTE, out_rank[k], tag, comm_,
              &requests_[r++]);
  MPI_Waitall(static_cast<int>(r), requests_.data(), MPI_STATUSES_IGNORE);
}

}  // namespace Isph
