// The Open MPI calls of `umvr render/run` under mpirun, in a module loaded only there
// (mpi_session.h), so that a run outside mpirun neither links nor starts MPI. C entry
// points only: the module and umvr share no C++ types.
#include <dlfcn.h>
#include <mpi.h>

#include <cstdint>
#include <cstdio>
#include <vector>

extern "C" {

// Initialise MPI; 0 on success, else a message in `error`.
int umvr_mpi_init(int* rank, int* size, char* error, int errorBytes) {
  // Open MPI's components are plugins that need libmpi's symbols global, which a module
  // opened RTLD_LOCAL does not give them: promote libmpi before MPI_Init.
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&MPI_Init), &info) && info.dli_fname)
    dlopen(info.dli_fname, RTLD_NOW | RTLD_GLOBAL | RTLD_NOLOAD);
  if (MPI_Init(nullptr, nullptr) != MPI_SUCCESS) {
    std::snprintf(error, std::size_t(errorBytes), "MPI_Init failed");
    return 1;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  return 0;
}

void umvr_mpi_barrier() { MPI_Barrier(MPI_COMM_WORLD); }

// Sum `count` floats of every rank into rank 0's `data` (in place), in chunks below 2^30.
void umvr_mpi_sum_to_root(float* data, std::uint64_t count) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  constexpr std::uint64_t kChunk = std::uint64_t(1) << 28;
  for (std::uint64_t at = 0; at < count; at += kChunk) {
    const int n = int(count - at < kChunk ? count - at : kChunk);
    if (rank == 0) MPI_Reduce(MPI_IN_PLACE, data + at, n, MPI_FLOAT, MPI_SUM, 0, MPI_COMM_WORLD);
    else MPI_Reduce(data + at, nullptr, n, MPI_FLOAT, MPI_SUM, 0, MPI_COMM_WORLD);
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

void umvr_mpi_finalize() { MPI_Finalize(); }

}  // extern "C"
