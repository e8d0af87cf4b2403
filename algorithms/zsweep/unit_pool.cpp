#include "unit_pool.h"

#include <stdexcept>

namespace umvr::zsweep {

void UnitPool::addChunk() {
  if (chunks_.size() >= (std::size_t(1) << (32 - kChunkShift)) - 1)
    throw std::runtime_error("zsweep: more than 4 billion live unit blocks");
  // Reserve the chunk table ahead so that it never reallocates while a chunk is being added
  // (the table is tiny: one pointer per MiB).
  if (chunks_.size() == chunks_.capacity()) chunks_.reserve(chunks_.empty() ? 64 : 2 * chunks_.size());
  void* p = resource_->allocate(kChunkBytes, alignof(UnitBlock));
  chunks_.push_back(static_cast<UnitBlock*>(p));
}

void UnitPool::releaseChunks() {
  for (UnitBlock* c : chunks_) resource_->deallocate(c, kChunkBytes, alignof(UnitBlock));
  chunks_.clear();
  reset();
}

}  // namespace umvr::zsweep
