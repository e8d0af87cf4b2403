// The Open MPI calls of `umvr render/run` under mpirun, in a module loaded only there
// (mpi_session.h), so that a run outside mpirun neither links nor starts MPI. C entry
// points only: the module and umvr share no C++ types.
#include <dlfcn.h>
#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <vector>

namespace {

// The frame's piece counter (mpi_session.h: PieceQueue), one int on rank 0 that every rank
// increments with an atomic fetch-and-add. MPI_Win_allocate lets ranks on one node share
// the memory itself (Open MPI's osc/sm), so a claim costs no message there.
MPI_Win pieceWindow = MPI_WIN_NULL;
int* pieceCounter = nullptr;

}  // namespace

extern "C" {

// Initialise MPI; 0 on success, else a message in `error`. *queue is 1 when the ranks can
// claim pieces from one another (MPI serves calls from the renderers' threads), else 0.
int umvr_mpi_init(int* rank, int* size, int* queue, char* error, int errorBytes) {
  // Open MPI's components are plugins that need libmpi's symbols global, which a module
  // opened RTLD_LOCAL does not give them: promote libmpi before MPI_Init.
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&MPI_Init), &info) && info.dli_fname)
    dlopen(info.dli_fname, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD);
  // Claims come from the renderer's worker threads, one at a time (the session locks).
  int provided = MPI_THREAD_SINGLE;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) {
    std::snprintf(error, std::size_t(errorBytes), "MPI_Init_thread failed");
    return 1;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  *queue = 0;
  if (provided >= MPI_THREAD_SERIALIZED &&
      MPI_Win_allocate(*rank == 0 ? MPI_Aint(sizeof(int)) : 0, int(sizeof(int)), MPI_INFO_NULL, MPI_COMM_WORLD,
                       &pieceCounter, &pieceWindow) == MPI_SUCCESS) {
    MPI_Win_lock_all(0, pieceWindow);
    *queue = 1;
  }
  return 0;
}

// Collective: the counter back to 0 for a new frame, once every rank is done claiming the
// last frame's pieces.
void umvr_mpi_queue_start() {
  MPI_Barrier(MPI_COMM_WORLD);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0) {
    const int zero = 0;
    MPI_Accumulate(&zero, 1, MPI_INT, 0, 0, 1, MPI_INT, MPI_REPLACE, pieceWindow);
    MPI_Win_flush(0, pieceWindow);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

// The counter's value before this rank's increment.
int umvr_mpi_queue_next() {
  const int one = 1;
  int claimed = 0;
  MPI_Fetch_and_op(&one, &claimed, MPI_INT, 0, 0, MPI_SUM, pieceWindow);
  MPI_Win_flush(0, pieceWindow);
  return claimed;
}

void umvr_mpi_barrier() { MPI_Barrier(MPI_COMM_WORLD); }

// Sum `count` floats of every rank into rank 0's `data`, rank by rank, in messages of
// `chunkCount` floats (the same on every rank) received into rank 0's `scratch` of that many
// (null on the others, which send). Not MPI_Reduce: its root allocated a temporary of the
// message's size in every call, and on this VM the first touch of those fresh pages made the
// first frames' 16 MB reduce take 60-100 ms against 4 ms once the allocator reused them; a
// scratch the session touched before the frame costs the same in every frame.
void umvr_mpi_sum_to_root(float* data, std::uint64_t count, float* scratch, std::uint64_t chunkCount) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::uint64_t chunk = chunkCount == 0 ? 1 : chunkCount < (std::uint64_t(1) << 30) ? chunkCount : (std::uint64_t(1) << 30);
  for (std::uint64_t at = 0; at < count; at += chunk) {
    const int n = int(count - at < chunk ? count - at : chunk);
    if (rank != 0) {
      MPI_Send(data + at, n, MPI_FLOAT, 0, 0, MPI_COMM_WORLD);
      continue;
    }
    for (int from = 1; from < size; ++from) {
      MPI_Recv(scratch, n, MPI_FLOAT, from, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      float* out = data + at;
      for (int i = 0; i < n; ++i) out[i] += scratch[i];
    }
  }
}

// Every rank's text to rank 0, which gets sink(context, rank, text, length) per rank in order.
void umvr_mpi_gather_text(const char* text, std::uint64_t length,
                          void (*sink)(void*, int, const char*, std::uint64_t), void* context) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int mine = int(length);
  std::vector<int> lengths(rank == 0 ? std::size_t(size) : 0), offsets(lengths.size());
  MPI_Gather(&mine, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<char> all;
  if (rank == 0) {
    int total = 0;
    for (int r = 0; r < size; ++r) offsets[std::size_t(r)] = total, total += lengths[std::size_t(r)];
    all.resize(std::size_t(total));
  }
  MPI_Gatherv(text, mine, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  if (rank == 0)
    for (int r = 0; r < size; ++r)
      sink(context, r, all.data() + offsets[std::size_t(r)], std::uint64_t(lengths[std::size_t(r)]));
}

// The largest of every rank's value, on every rank.
double umvr_mpi_max(double value) {
  double out = value;
  MPI_Allreduce(&value, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

void umvr_mpi_finalize() {
  if (pieceWindow != MPI_WIN_NULL) {
    MPI_Win_unlock_all(pieceWindow);
    MPI_Win_free(&pieceWindow);
  }
  MPI_Finalize();
}

}  // extern "C"
