// Heap truth for the memory comparison (ARCHITECTURE.md §5): every structure an algorithm builds
// is allocated through a CountingResource under its own name, so that current and peak bytes
// are known per structure, and memory() can be checked against what was really allocated.
// Structures that exist only to produce a statistic (a histogram counter) are allocated from
// statistics(name): counted in their own totals, never in the algorithm's (ARCHITECTURE.md).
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

// Whose bytes a structure's are: the algorithm's (what Table 2 compares) or the suite's
// statistics, which no paper's algorithm holds.
enum class Account { Algorithm, Statistics };
const char* accountName(Account a);

// Counts bytes per named structure; allocates from the global heap. Counting is atomic, so
// render threads may allocate (rarely, never per ray).
class CountingResource {
 public:
  class Named : public std::pmr::memory_resource {
   public:
    Named(CountingResource& owner, std::string name, Account account)
        : owner_(owner), name_(std::move(name)), account_(account) {}
    std::uint64_t currentBytes() const { return current_.load(); }
    std::uint64_t peakBytes() const { return peak_.load(); }
    const std::string& name() const { return name_; }
    Account account() const { return account_; }

   private:
    void* do_allocate(std::size_t bytes, std::size_t align) override;
    void do_deallocate(void* p, std::size_t bytes, std::size_t align) override;
    bool do_is_equal(const std::pmr::memory_resource& o) const noexcept override { return this == &o; }

    CountingResource& owner_;
    std::string name_;
    Account account_;
    std::atomic<std::uint64_t> current_{0}, peak_{0};
  };

  CountingResource() = default;
  CountingResource(const CountingResource&) = delete;
  CountingResource& operator=(const CountingResource&) = delete;

  // The resource for one of the algorithm's structures; the same name gives the same resource.
  std::pmr::memory_resource* named(const std::string& name);
  // The resource for a statistics-only structure: counted apart, in statistics*Bytes().
  std::pmr::memory_resource* statistics(const std::string& name);
  const Named* find(const std::string& name) const;

  // The algorithm's bytes (statistics excluded).
  std::uint64_t currentBytes() const { return current_.load(); }
  std::uint64_t peakBytes() const { return peak_.load(); }
  std::uint64_t statisticsCurrentBytes() const { return statisticsCurrent_.load(); }
  std::uint64_t statisticsPeakBytes() const { return statisticsPeak_.load(); }
  std::vector<const Named*> structures() const;

 private:
  friend class Named;
  static void add(std::atomic<std::uint64_t>& current, std::atomic<std::uint64_t>& peak, std::uint64_t bytes);
  std::pmr::memory_resource* resource(const std::string& name, Account account);
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<Named>> named_;
  std::atomic<std::uint64_t> current_{0}, peak_{0};
  std::atomic<std::uint64_t> statisticsCurrent_{0}, statisticsPeak_{0};
};

// What an algorithm says it holds: bytes per named structure, computed by the algorithm from
// its own containers (a test checks it against the CountingResource).
struct MemoryEntry {
  std::string name;
  Lifetime lifetime;
  std::uint64_t currentBytes;  // held now (after the last frame)
  std::uint64_t peakBytes;     // the most held at once during prepare and the frames so far
  Account account = Account::Algorithm;
};

struct MemoryReport {
  std::vector<MemoryEntry> entries;
  std::uint64_t peakTotalBytes = 0;       // the algorithm's: peak of the sum (not the sum of peaks)
  std::uint64_t statisticsPeakBytes = 0;  // peak of the statistics structures' sum
  // The algorithm's entries only.
  std::uint64_t persistentBytes() const;
  std::uint64_t currentBytes() const;
  std::uint64_t statisticsCurrentBytes() const;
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
