#include "memory.h"

#include <algorithm>
#include <new>
#include <stdexcept>

namespace umvr {

const char* lifetimeName(Lifetime l) {
  switch (l) {
    case Lifetime::Persistent: return "persistent";
    case Lifetime::PerFrame: return "per frame";
    case Lifetime::PerVisibleFace: return "per visible face";
  }
  return "?";
}

const char* accountName(Account a) { return a == Account::Statistics ? "statistics" : "algorithm"; }

void CountingResource::add(std::atomic<std::uint64_t>& current, std::atomic<std::uint64_t>& peak,
                           std::uint64_t bytes) {
  const std::uint64_t now = current.fetch_add(bytes) + bytes;
  std::uint64_t seen = peak.load();
  while (now > seen && !peak.compare_exchange_weak(seen, now)) {
  }
}

void* CountingResource::Named::do_allocate(std::size_t bytes, std::size_t align) {
  void* p = ::operator new(bytes, std::align_val_t(align));
  add(current_, peak_, bytes);
  if (account_ == Account::Statistics)
    add(owner_.statisticsCurrent_, owner_.statisticsPeak_, bytes);
  else
    add(owner_.current_, owner_.peak_, bytes);
  return p;
}

void CountingResource::Named::do_deallocate(void* p, std::size_t bytes, std::size_t align) {
  ::operator delete(p, bytes, std::align_val_t(align));
  current_ -= bytes;
  (account_ == Account::Statistics ? owner_.statisticsCurrent_ : owner_.current_) -= bytes;
}

std::pmr::memory_resource* CountingResource::named(const std::string& name) {
  return resource(name, Account::Algorithm);
}

std::pmr::memory_resource* CountingResource::statistics(const std::string& name) {
  return resource(name, Account::Statistics);
}

std::pmr::memory_resource* CountingResource::resource(const std::string& name, Account account) {
  std::lock_guard lock(mutex_);
  auto& slot = named_[name];
  if (!slot) slot = std::make_unique<Named>(*this, name, account);
  if (slot->account() != account)
    throw std::logic_error("CountingResource: structure " + name + " asked for in two accounts");
  return slot.get();
}

const CountingResource::Named* CountingResource::find(const std::string& name) const {
  std::lock_guard lock(mutex_);
  auto it = named_.find(name);
  return it == named_.end() ? nullptr : it->second.get();
}

std::vector<const CountingResource::Named*> CountingResource::structures() const {
  std::lock_guard lock(mutex_);
  std::vector<const Named*> out;
  for (const auto& [name, r] : named_) out.push_back(r.get());
  return out;
}

std::uint64_t MemoryReport::persistentBytes() const {
  std::uint64_t s = 0;
  for (const auto& e : entries)
    if (e.lifetime == Lifetime::Persistent && e.account == Account::Algorithm) s += e.currentBytes;
  return s;
}

std::uint64_t MemoryReport::currentBytes() const {
  std::uint64_t s = 0;
  for (const auto& e : entries)
    if (e.account == Account::Algorithm) s += e.currentBytes;
  return s;
}

std::uint64_t MemoryReport::statisticsCurrentBytes() const {
  std::uint64_t s = 0;
  for (const auto& e : entries)
    if (e.account == Account::Statistics) s += e.currentBytes;
  return s;
}

const MemoryEntry* MemoryReport::find(const std::string& name) const {
  for (const auto& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

void mergeMemoryEntries(std::vector<MemoryEntry>& into, const std::vector<MemoryEntry>& more) {
  for (const MemoryEntry& m : more) {
    auto same = std::find_if(into.begin(), into.end(), [&](const MemoryEntry& e) { return e.name == m.name; });
    if (same == into.end()) {
      into.push_back(m);
    } else {
      same->currentBytes += m.currentBytes;
      same->peakBytes += m.peakBytes;
    }
  }
}

}  // namespace umvr
