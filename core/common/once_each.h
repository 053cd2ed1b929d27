#pragma once
// OnceEach: the "computed yet?" flags of a table whose items are computed the first time a reader
// needs them. Each item is computed exactly once, even when several threads ask for it at once
// (the others wait for it); a reader that finds it ready pays one acquire load. Why: a table whose
// items are pure functions of their index gives the same bits whichever thread, in whichever
// order, computes them, so laziness costs nothing in determinism and saves the items no one reads.
// The compute function must not, directly or through a TBB task it waits for, ask for an item
// of the same table (a thread would wait for itself).
#include <atomic>
#include <cstddef>
#include <memory>
#include <mutex>

namespace skyrender {

class OnceEach {
 public:
  OnceEach() = default;
  explicit OnceEach(std::size_t n) : flags_(std::make_unique<Flag[]>(n)), n_(n) {}

  // Runs compute() for item i unless it ran before (or is running: then waits for it).
  template <class Compute>
  void ensure(std::size_t i, Compute&& compute) const {
    Flag& f = flags_[i];
    // The flag first (acquire: a reader that sees it set sees what compute() wrote); call_once
    // makes the first readers of an item wait for the one that computes it.
    if (!f.ready.load(std::memory_order_acquire)) compute_once(f, compute);
  }

  // Forgets every item (they are computed again when next asked for). Not concurrent with ensure().
  void reset() { flags_ = std::make_unique<Flag[]>(n_); }

  std::size_t size() const { return n_; }
  // Items computed so far (for tests and benchmarks).
  std::size_t ready_count() const {
    std::size_t k = 0;
    for (std::size_t i = 0; i < n_; ++i) k += flags_[i].ready.load(std::memory_order_acquire) ? 1 : 0;
    return k;
  }

 private:
  struct Flag {
    std::once_flag once;
    std::atomic<bool> ready{false};
  };
  std::unique_ptr<Flag[]> flags_;
  std::size_t n_ = 0;

  // Out of line: the readers' loop keeps only the load and the branch.
  template <class Compute>
  [[gnu::noinline]] static void compute_once(Flag& f, Compute& compute) {
    std::call_once(f.once, [&] {
      compute();
      f.ready.store(true, std::memory_order_release);
    });
  }
};

}  // namespace skyrender
