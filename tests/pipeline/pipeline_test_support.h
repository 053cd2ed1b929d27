#pragma once
// Helpers of the pipeline tests: running the real `skyrender` executable (SKYRENDER_BINARY) as
// users and scripts do, temporary folders, file bytes.
#include <string>
#include <vector>
#include <filesystem>

namespace skyrender::pipeline_test {

struct CommandResult {
  int exit_code = -1;       // the process's exit status; 128 + signal when a signal ended it
  bool signalled = false;   // ended by a signal (a crash, unless the test sent it)
  std::string out;          // stdout
  std::string err;          // stderr
};

// Runs SKYRENDER_BINARY with `args` (no shell: each element one argument), limited to 20 min of
// CPU and 4 GB (pipeline_test_support.cpp). `env` entries
// "NAME=value" are added to the environment.
CommandResult run_skyrender(const std::vector<std::string>& args, const std::vector<std::string>& env = {});

// Starts SKYRENDER_BINARY with `args` in the background, stdout and stderr into `log_file`.
int spawn_skyrender(const std::vector<std::string>& args, const std::string& log_file, const std::vector<std::string>& env = {});
// Waits for a process started by spawn_skyrender: its exit status, 128 + signal when a signal ended it.
int wait_for(int pid, bool* signalled = nullptr);

// A fresh empty folder under the system temp folder, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& child) const { return (path_ / child).string(); }

 private:
  std::filesystem::path path_;
};

std::string file_bytes(const std::filesystem::path& file);
void write_text(const std::filesystem::path& file, const std::string& text);

// Every regular file below `dir` (recursively), relative paths, sorted.
std::vector<std::string> files_below(const std::filesystem::path& dir);

// The source tree's folder of this area's data: SKYRENDER_SOURCE_DIR/tests/<name>.
std::filesystem::path source_tests_dir(const std::string& name);

// The XDG_CACHE_HOME of the tests' runs of the executable: one per build, shared by every test
// that needs an atmosphere's full-resolution tables (SKYRENDER_TEST_MODEL_CACHE), so that each
// test process does not recompute them.
std::string shared_cache_dir();
// The folder where those runs keep their tables (shared_cache_dir()/skyrender): what a test that
// builds a model in process passes as its cache_dir, to share the same tables.
std::string shared_table_dir();

}  // namespace skyrender::pipeline_test
