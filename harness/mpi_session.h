// Sort-first rendering over MPI ranks (ARCHITECTURE.md §8): under mpirun every rank loads the
// mesh, renders its FrameShare of the pixels with its threads, and rank 0 assembles the image
// (a sum: the others' pixels are cleared) and writes every output. Outside mpirun there is no
// session and nothing of MPI is loaded.
#pragma once
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "../algorithms/common/image.h"
#include "../algorithms/common/parallel.h"

namespace umvr {

class MpiSession : public PieceQueue {
 public:
  // A session when this process was started by an MPI launcher (its environment says so),
  // else null. Throws InputError when it was, but umvr was built without MPI.
  static std::unique_ptr<MpiSession> fromEnvironment();
  ~MpiSession() override;
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }
  // This rank's share of every frame: the pieces it claims from the ranks' common queue,
  // or, where MPI cannot serve the renderer's threads, the interleaved static share.
  FrameShare share() { return {rank_, size_, queue_ ? this : nullptr}; }
  // How the ranks split a frame ("queue" or "interleave"), the pieces the last frame was
  // cut into, and how many of them this rank claimed: what shows that the queue was used.
  const char* shareMode() const { return queue_ ? "queue" : "interleave"; }
  int framePieces() const { return pieces_; }
  std::uint64_t piecesClaimed() const { return piecesClaimed_; }

  void start(int pieces) override;
  int next() override;

  void barrier() const;
  // Rank 0's image becomes the sum of every rank's (each rank's share of the frame), received
  // rank by rank in messages of kAssemblyMessageFloats.
  void assembleOnRoot(Image& image) const;
  // 8 MiB: a 1024² RGBA float image in two messages.
  static constexpr std::size_t kAssemblyMessageFloats = std::size_t(1) << 21;
  // Every rank's text, in rank order, on rank 0 (empty elsewhere).
  std::vector<std::string> gatherOnRoot(const std::string& text) const;
  double maxOverRanks(double value) const;

 private:
  struct Api;
  MpiSession(std::unique_ptr<Api> api, int rank, int size, bool queue);
  std::unique_ptr<Api> api_;
  int rank_ = 0, size_ = 1;
  bool queue_ = false;
  std::mutex claim_;
  // Rank 0's receive buffer for the assembly, held for the session and counted in rank 0's
  // peak RSS, not in any renderer's memory.
  mutable std::vector<float> assemblyScratch_;
  int pieces_ = 0;
  std::uint64_t piecesClaimed_ = 0;
};

// Whether the environment says an MPI launcher started this process (Open MPI, PMI, PMIx).
bool launchedByMpi();

}  // namespace umvr
