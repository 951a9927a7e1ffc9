// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \brief Point-to-point exchange of fixed-size items with the ranks that share data: built once
/// from per-destination counts (one MPI_Alltoall), then reused for every exchange of buffers of
/// that shape, forwards (halo update) or backwards (replies to the senders).
#include <mpi.h>
#include <cstddef>
#include <vector>

namespace Isph {

class ExchangePlan {
public:
  ExchangePlan() = default;
  /// send_count[q]: items this rank sends to rank q, grouped by q in the send buffer.
  ExchangePlan(MPI_Comm comm, const std::vector<int>& send_count);

  int numSend() const { return total_send_; }
  int numRecv() const { return total_recv_; }
  const std::vector<int>& recvRanks() const { return recv_rank_; }
  const std::vector<int>& recvOffsets() const { return recv_offset_; }  ///< item offsets, one per recvRanks() + end
  const std::vector<int>& sendRanks() const { return send_rank_; }
  const std::vector<int>& sendOffsets() const { return send_offset_; }

  /// Sends numSend() items of item_bytes each from `send`, receives numRecv() into `recv`.
  /// Buffers may be device memory (MPI must then be device-aware); they must be ready (fenced).
  void forward(const void* send, void* recv, std::size_t item_bytes) const;
  /// The reverse: what was received returns to its senders (recv-shaped in, send-shaped out).
  void backward(const void* recv_shaped, void* send_shaped, std::size_t item_bytes) const;

private:
  void run(const void* out, const std::vector<int>& out_rank, const std::vector<int>& out_offset, void* in, const std::vector<int>& in_rank,
           const std::vector<int>& in_offset, std::size_t item_bytes) const;
  MPI_Comm comm_ = MPI_COMM_NULL;
  std::vector<int> send_rank_, send_offset_{0}, recv_rank_, recv_offset_{0};
  int total_send_ = 0, total_recv_ = 0;
  mutable std::vector<MPI_Request> requests_;
};

}  // namespace Isph
