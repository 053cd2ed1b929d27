#pragma once
// An advisory lock on a cache entry, held by one process at a time (flock(2) on "<entry>.lock").
// Why: the tasks of a farm job on one node, or the tests of one ctest run, that need the same
// tables at once would each spend the same minutes computing them; with the lock the first
// computes and writes the entry while the others wait, then read it. Advisory only: the cache
// stays correct without it (entries are written atomically and checked on load), so a folder where
// the lock file cannot be created (read-only, a filesystem without flock) just goes unlocked.
#include <filesystem>

namespace skyrender {

class CacheEntryLock {
 public:
  // Blocks until this process holds the lock of `entry` (or gives up silently, see above).
  explicit CacheEntryLock(const std::filesystem::path& entry);
  ~CacheEntryLock();  // releases it (the lock file stays: removing it would race a waiter)
  CacheEntryLock(const CacheEntryLock&) = delete;
  CacheEntryLock& operator=(const CacheEntryLock&) = delete;

  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace skyrender
