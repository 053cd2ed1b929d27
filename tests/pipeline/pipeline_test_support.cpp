#include "tests/pipeline/pipeline_test_support.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace skyrender::pipeline_test {

namespace fs = std::filesystem;

namespace {

// A runaway child (an input that makes a parser loop and allocate without end) must fail its
// test, not take the machine: at most 4 GB of address space (under AddressSanitizer, whose shadow
// memory is a huge reservation, ASan's own 4 GB RSS limit instead) and 20 min of CPU (a frame of
// the reference model under ASan takes over a minute).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kLimitAddressSpace = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kLimitAddressSpace = false;
#else
constexpr bool kLimitAddressSpace = true;
#endif
#else
constexpr bool kLimitAddressSpace = true;
#endif

void limit_resources_of_child() {
  const rlimit cpu{1200, 1200};
  ::setrlimit(RLIMIT_CPU, &cpu);
  if (kLimitAddressSpace) {
    const rlimit as{4ull << 30, 4ull << 30};
    ::setrlimit(RLIMIT_AS, &as);
  }
}

struct Argv {
  std::vector<std::string> argv_s, env_s;
  std::vector<char*> argv, envp;
  Argv(const std::vector<std::string>& args, const std::vector<std::string>& env) {
    argv_s = {SKYRENDER_BINARY};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (char** e = environ; *e; ++e) env_s.emplace_back(*e);
    env_s.insert(env_s.end(), env.begin(), env.end());
    if (!kLimitAddressSpace) {  // under ASan, its own RSS watchdog stands in for RLIMIT_AS
      auto it = std::find_if(env_s.begin(), env_s.end(), [](const std::string& e) { return e.rfind("ASAN_OPTIONS=", 0) == 0; });
      if (it == env_s.end()) env_s.push_back("ASAN_OPTIONS=hard_rss_limit_mb=4096");
      else *it += ":hard_rss_limit_mb=4096";
    }
    for (auto& e : env_s) envp.push_back(e.data());
    envp.push_back(nullptr);
  }
};

}  // namespace

int spawn_skyrender(const std::vector<std::string>& args, const std::string& log_file, const std::vector<std::string>& env) {
  Argv a(args, env);
  const int log = ::open(log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot open " + log_file);
  const pid_t pid = ::fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    ::dup2(log, 1);
    ::dup2(log, 2);
    limit_resources_of_child();
    ::execve(a.argv[0], a.argv.data(), a.envp.data());
    ::_exit(127);
  }
  ::close(log);
  if (pid < 0) throw std::runtime_error(std::string("cannot fork: ") + std::strerror(errno));
  return pid;
}

int wait_for(int pid, bool* signalled) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (signalled) *signalled = WIFSIGNALED(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

CommandResult run_skyrender(const std::vector<std::string>& args, const std::vector<std::string>& env) {
  Argv a(args, env);

  int out_pipe[2], err_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0 || ::pipe2(err_pipe, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = ::fork();
  if (pid == 0) {  // only async-signal-safe calls until exec
    ::dup2(out_pipe[1], 1);
    ::dup2(err_pipe[1], 2);
    limit_resources_of_child();
    ::execve(a.argv[0], a.argv.data(), a.envp.data());
    ::_exit(127);
  }
  ::close(out_pipe[1]);
  ::close(err_pipe[1]);
  if (pid < 0) throw std::runtime_error(std::string("cannot fork: ") + std::strerror(errno));

  CommandResult r;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_fds = 2;
  char buf[4096];
  while (open_fds > 0) {
    if (::poll(fds, 2, -1) < 0) break;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(fds[i].fd, buf, sizeof buf);
      if (n > 0) {
        sinks[i]->append(buf, static_cast<std::size_t>(n));
      } else {
        ::close(fds[i].fd);
        fds[i].fd = -1;
        --open_fds;
      }
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status)) {
    r.exit_code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signalled = true;
    r.exit_code = 128 + WTERMSIG(status);
  }
  return r;
}

TempDir::TempDir(const std::string& name) {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() / ("skyrender_pipeline_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

std::vector<std::string> files_below(const fs::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::exists(dir, ec)) return files;
  // A render may rename or remove its temporary files while we list: a file gone between the
  // listing and the look at it is not an error, and the relative name needs no look at the disk
  // (fs::relative canonicalises, and threw for a temporary file renamed meanwhile).
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    if (e.is_regular_file(ec)) files.push_back(e.path().lexically_relative(dir).string());
  std::sort(files.begin(), files.end());
  return files;
}

fs::path source_tests_dir(const std::string& name) { return fs::path(SKYRENDER_SOURCE_DIR) / "tests" / name; }

std::string shared_cache_dir() { return SKYRENDER_PIPELINE_CACHE_DIR; }
std::string shared_table_dir() { return SKYRENDER_PIPELINE_TABLE_DIR; }

}  // namespace skyrender::pipeline_test
