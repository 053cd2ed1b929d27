// CacheEntryLock: one holder at a time across processes, and a folder where the lock cannot be
// taken does not stop the caller.
#include "core/common/file_lock.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace skyrender {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const char* name) {
  const fs::path d = fs::temp_directory_path() / ("skyrender-file-lock-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A child takes the lock, says so, holds it for a while and leaves a mark before releasing it:
// the parent, asking for the lock once the child holds it, must get it only after the mark.
TEST(CacheEntryLock, ASecondProcessWaitsForTheFirst) {
  const fs::path d = scratch("wait");
  const fs::path entry = d / "tables.bin", holding = d / "holding", released = d / "released";
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    {
      CacheEntryLock lock(entry);
      std::ofstream(holding) << (lock.held() ? "1" : "0");
      ::usleep(300000);
      std::ofstream(released) << "1";
    }
    ::_exit(0);
  }
  while (!fs::exists(holding)) ::usleep(1000);
  {
    CacheEntryLock lock(entry);
    EXPECT_TRUE(lock.held());
    EXPECT_TRUE(fs::exists(released)) << "the lock was taken while another process held it";
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  std::ifstream in(holding);
  char held = 0;
  in >> held;
  EXPECT_EQ(held, '1');
  fs::remove_all(d);
}

// Released on destruction: the same process takes it again at once.
TEST(CacheEntryLock, ReleasedWhenDestroyed) {
  const fs::path d = scratch("again");
  { CacheEntryLock a(d / "x.bin"); EXPECT_TRUE(a.held()); }
  { CacheEntryLock b(d / "x.bin"); EXPECT_TRUE(b.held()); }
  fs::remove_all(d);
}

// A folder that cannot exist (its parent is a file): no lock, no exception, no hang.
TEST(CacheEntryLock, UnwritableFolderGoesUnlocked) {
  const fs::path d = scratch("file");
  std::ofstream(d / "plain") << "x";
  CacheEntryLock lock(d / "plain" / "sub" / "tables.bin");
  EXPECT_FALSE(lock.held());
  fs::remove_all(d);
}

}  // namespace
}  // namespace skyrender
