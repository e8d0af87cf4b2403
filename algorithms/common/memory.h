// Heap truth for the memory comparison (DESIGN.md §5): every structure an algorithm builds
// is allocated through a CountingResource under its own name, so that current and peak bytes
// are known per structure, and memory() can be checked against what was really allocated.
#pragma once
#include <cstddef>
#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <memory>
#include <memory_resource>
#include <string>
#include <vector>

namespace umvr {

enum class Lifetime { Persistent, PerFrame, PerVisibleFace };
const char* lifetimeName(Lifetime l);

// Counts bytes per named structure; allocates from the global heap. Counting is atomic, so
// render threads may allocate (rarely, never per ray).
class CountingResource {
 public:
  class Named : public std::pmr::memory_resource {
   public:
    Named(CountingResource& owner, std::string name) : owner_(owner), name_(std::move(name)) {}
    std::uint64_t currentBytes() const { return current_.load(); }
    std::uint64_t peakBytes() const { return peak_.load(); }
    const std::string& name() const { return name_; }

   private:
    void* do_allocate(std::size_t bytes, std::size_t align) override;
    void do_deallocate(void* p, std::size_t bytes, std::size_t align) override;
    bool do_is_equal(const std::pmr::memory_resource& o) const noexcept override { return this == &o; }

    CountingResource& owner_;
    std::string name_;
    std::atomic<std::uint64_t> current_{0}, peak_{0};
  };

  CountingResource() = default;
  CountingResource(const CountingResource&) = delete;
  CountingResource& operator=(const CountingResource&) = delete;

  // The resource for one structure; the same name gives the same resource.
  std::pmr::memory_resource* named(const std::string& name);
  const Named* find(const std::string& name) const;

  std::uint64_t currentBytes() const { return current_.load(); }
  std::uint64_t peakBytes() const { return peak_.load(); }
  std::vector<const Named*> structures() const;

 private:
  friend class Named;
  static void add(std::atomic<std::uint64_t>& current, std::atomic<std::uint64_t>& peak, std::uint64_t bytes);
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<Named>> named_;
  std::atomic<std::uint64_t> current_{0}, peak_{0};
};

// What an algorithm says it holds: bytes per named structure, computed by the algorithm from
// its own containers (a test checks it against the CountingResource).
struct MemoryEntry {
  std::string name;
  Lifetime lifetime;
  std::uint64_t currentBytes;  // held now (after the last frame)
  std::uint64_t peakBytes;     // the most held at once during prepare and the frames so far
};

struct MemoryReport {
  std::vector<MemoryEntry> entries;
  std::uint64_t peakTotalBytes = 0;  // peak of the sum (not the sum of peaks)
  std::uint64_t persistentBytes() const;
  std::uint64_t currentBytes() const;
  const MemoryEntry* find(const std::string& name) const;
};

// Add `more` into `into`: an entry of the same name adds its bytes (a per-thread structure
// is reported once, for all threads; its peak is the sum of the threads' peaks, an upper
// bound), a new name is appended.
void mergeMemoryEntries(std::vector<MemoryEntry>& into, const std::vector<MemoryEntry>& more);

// Bytes a pmr container holds from its resource, for memory() implementations.
template <class Vec>
std::uint64_t capacityBytes(const Vec& v) {
  return std::uint64_t(v.capacity()) * sizeof(typename Vec::value_type);
}

}  // namespace umvr
