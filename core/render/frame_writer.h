#pragma once
// FrameWriter: writes finished frames (EXR, and PNG through the DisplayEncoder) on background
// threads, so that encoding and compression overlap the ray casting and shading of the next
// frames. A bounded queue: up to `depth` frames in flight (each with its own image buffer); each
// frame's EXR and PNG are two jobs, taken in submission order by `workers` threads, so that the
// two files of one frame, or the files of consecutive frames, encode at once. submit() blocks only
// when `depth` frames are in flight (then for the oldest). Frames land in submission order
// (submit() and wait() return the finished ones, oldest first). Every file is a function of its
// frame's pixels and metadata alone: the bytes do not depend on the depth, the worker count or the
// thread count (tested). A job's exception is rethrown, in frame order, by submit() or wait().
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/output/display_encoder.h"
#include "core/output/frame_image.h"
#include "core/scene/scene.h"

namespace skyrender {

struct FrameFiles {
  int frame = 0;
  std::filesystem::path exr, png;  // empty: not written
};

struct WriteDone {
  int frame = 0;
  double write_ms = 0.0;  // encoding and file writes, summed over the frame's jobs
  std::chrono::steady_clock::time_point finished;  // when its last job ended
};

class FrameWriter {
 public:
  static constexpr int kDefaultDepth = 3, kDefaultWorkers = 2;
  // The workers for a render on `render_threads` threads: two, or half the threads where that is
  // more; and the frames in flight that keep them busy (two jobs a frame). Why: a frame's EXR and
  // PNG take ~30 ms of CPU at 1280x720 (docs/performance.md, "Writing") while its rendering
  // spreads over every thread: two workers keep up with two threads but would cap a 16-thread job
  // at ~35 frames/s. Up to 5 threads these are the defaults (2 workers, 3 frames).
  static int workers_for(int render_threads) { return render_threads / 2 > kDefaultWorkers ? render_threads / 2 : kDefaultWorkers; }
  static int depth_for(int workers) { return workers / 2 + 2; }
  FrameWriter(const OutputSettings& output, const DisplayEncoder* encoder, double exposure_scale, std::string display_view,
              int depth = kDefaultDepth, int workers = kDefaultWorkers);
  ~FrameWriter();  // waits for the jobs in flight (their errors are lost)
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // Queues `image` (swapped with a free buffer of the writer: the caller gets back a buffer of the
  // same size and layers to render the next frame into); first waits for the oldest frame when
  // `depth` are in flight. Returns the frames that have finished, oldest first.
  std::vector<WriteDone> submit(const FrameFiles& files, FrameImage& image, Metadata metadata);
  // Waits for every frame in flight; returns them, oldest first.
  std::vector<WriteDone> wait();

 private:
  struct Slot {
    FrameImage image;
    FrameFiles files;
    Metadata metadata;
    int jobs_left = 0;
    double write_ms = 0.0;
    std::chrono::steady_clock::time_point finished;
    std::exception_ptr error;
  };
  struct Job {
    Slot* slot;
    bool png;
  };
  void work();
  void run(const Job& job);
  // Pops the finished frames at the head of the queue (in order); rethrows the first error.
  std::vector<WriteDone> collect_locked();

  OutputSettings output_;
  const DisplayEncoder* encoder_;
  double exposure_scale_;
  std::string display_view_;
  std::size_t depth_;

  std::mutex mutex_;
  std::condition_variable job_ready_, job_done_;
  std::deque<Job> jobs_;
  std::deque<Slot*> in_flight_;      // submission order
  std::vector<Slot*> free_;
  std::vector<std::unique_ptr<Slot>> slots_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace skyrender
