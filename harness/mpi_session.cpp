#include "mpi_session.h"

#include <cstdlib>
#include <type_traits>

#include "../algorithms/common/error.h"
#include "../algorithms/common/module_loader.h"

namespace umvr {

struct MpiSession::Api {
  int (*init)(int*, int*, int*, char*, int);
  void (*queueStart)();
  int (*queueNext)();
  void (*barrier)();
  void (*sumToRoot)(float*, std::uint64_t, float*, std::uint64_t);
  void (*gatherText)(const char*, std::uint64_t, void (*)(void*, int, const char*, std::uint64_t), void*);
  double (*max)(double);
  void (*finalize)();
};

bool launchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

std::unique_ptr<MpiSession> MpiSession::fromEnvironment() {
  if (!launchedByMpi()) return nullptr;
  const std::string purpose = "mpirun (sort-first rendering over ranks)";
  auto api = std::make_unique<Api>();
  auto load = [&](auto& f, const char* symbol) {
    f = reinterpret_cast<std::remove_reference_t<decltype(f)>>(moduleSymbol("umvr_mpi", symbol, purpose));
  };
  load(api->init, "umvr_mpi_init");
  load(api->queueStart, "umvr_mpi_queue_start");
  load(api->queueNext, "umvr_mpi_queue_next");
  load(api->barrier, "umvr_mpi_barrier");
  load(api->sumToRoot, "umvr_mpi_sum_to_root");
  load(api->gatherText, "umvr_mpi_gather_text");
  load(api->max, "umvr_mpi_max");
  load(api->finalize, "umvr_mpi_finalize");
  int rank = 0, size = 1, queue = 0;
  char error[256] = {};
  if (api->init(&rank, &size, &queue, error, int(sizeof error)) != 0) throw InputError(purpose + ": " + error);
  return std::unique_ptr<MpiSession>(new MpiSession(std::move(api), rank, size, queue != 0));
}

MpiSession::MpiSession(std::unique_ptr<Api> api, int rank, int size, bool queue)
    : api_(std::move(api)), rank_(rank), size_(size), queue_(queue) {
  // Touched here (value-initialised), before any timed frame.
  if (rank_ == 0 && size_ > 1) assemblyScratch_.assign(kAssemblyMessageFloats, 0.0f);
}

void MpiSession::start(int pieces) {
  pieces_ = pieces;
  piecesClaimed_ = 0;
  api_->queueStart();
}

int MpiSession::next() {
  const std::lock_guard<std::mutex> lock(claim_);
  const int k = api_->queueNext();
  if (k >= pieces_) return -1;
  ++piecesClaimed_;
  return k;
}

MpiSession::~MpiSession() { api_->finalize(); }

void MpiSession::barrier() const { api_->barrier(); }

void MpiSession::assembleOnRoot(Image& image) const {
  if (image.width() > 0 && image.height() > 0)
    api_->sumToRoot(image.pixel(0, 0), std::uint64_t(image.width()) * std::uint64_t(image.height()) * 4,
                    root() ? assemblyScratch_.data() : nullptr, kAssemblyMessageFloats);
}

std::vector<std::string> MpiSession::gatherOnRoot(const std::string& text) const {
  std::vector<std::string> all;
  api_->gatherText(
      text.data(), text.size(),
      [](void* context, int, const char* t, std::uint64_t n) {
        static_cast<std::vector<std::string>*>(context)->emplace_back(t, std::size_t(n));
      },
      &all);
  return all;
}

double MpiSession::maxOverRanks(double value) const { return api_->max(value); }

}  // namespace umvr
