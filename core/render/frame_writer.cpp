#include "core/render/frame_writer.h"

#include <algorithm>
#include <utility>

#include "core/common/stopwatch.h"
#include "core/output/image_writers.h"

namespace skyrender {

FrameWriter::FrameWriter(const OutputSettings& output, const DisplayEncoder* encoder, double exposure_scale, std::string display_view,
                         int depth, int workers)
    : output_(output), encoder_(encoder), exposure_scale_(exposure_scale), display_view_(std::move(display_view)),
      depth_(static_cast<std::size_t>(std::max(1, depth))) {
  for (std::size_t i = 0; i < depth_; ++i) {
    slots_.push_back(std::make_unique<Slot>());
    free_.push_back(slots_.back().get());
  }
  for (int i = 0; i < std::max(1, workers); ++i) workers_.emplace_back([this] { work(); });
}

FrameWriter::~FrameWriter() {
  {
    std::unique_lock lock(mutex_);
    job_done_.wait(lock, [&] { return jobs_.empty() && std::all_of(in_flight_.begin(), in_flight_.end(), [](Slot* s) { return s->jobs_left == 0; }); });
    stopping_ = true;
  }
  job_ready_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void FrameWriter::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      job_ready_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) return;
      job = jobs_.front();
      jobs_.pop_front();
    }
    run(job);
  }
}

void FrameWriter::run(const Job& job) {
  Slot& s = *job.slot;
  const auto t0 = Stopwatch::Clock::now();
  std::exception_ptr error;
  try {
    if (!job.png) {
      write_exr(s.files.exr.string(), s.image, s.metadata, output_.exr_compression, output_.exr_zip_level);
    } else {
      std::vector<std::uint8_t> rgb8;
      encoder_->encode(s.image, exposure_scale_, rgb8);
      Metadata png_meta = s.metadata;
      png_meta.push_back({"skyrender:display_view", display_view_});
      write_png(s.files.png.string(), s.image.width, s.image.height, rgb8, png_meta, output_.png_compression_level);
    }
  } catch (...) {
    error = std::current_exception();
  }
  const auto t1 = Stopwatch::Clock::now();
  {
    std::lock_guard lock(mutex_);
    s.write_ms += Stopwatch::ms_between(t0, t1);
    s.finished = std::max(s.finished, t1);
    if (error && !s.error) s.error = error;
    --s.jobs_left;
  }
  job_done_.notify_all();
}

std::vector<WriteDone> FrameWriter::collect_locked() {
  std::vector<WriteDone> done;
  while (!in_flight_.empty() && in_flight_.front()->jobs_left == 0) {
    Slot* s = in_flight_.front();
    in_flight_.pop_front();
    free_.push_back(s);
    if (s->error) {
      const std::exception_ptr e = s->error;
      s->error = nullptr;
      std::rethrow_exception(e);
    }
    done.push_back({s->files.frame, s->write_ms, s->finished});
  }
  return done;
}

std::vector<WriteDone> FrameWriter::submit(const FrameFiles& files, FrameImage& image, Metadata metadata) {
  std::unique_lock lock(mutex_);
  // A free buffer: when all are in flight, wait for the oldest frame.
  if (free_.empty()) job_done_.wait(lock, [&] { return in_flight_.front()->jobs_left == 0; });
  std::vector<WriteDone> done = collect_locked();
  Slot* s = free_.back();
  free_.pop_back();
  std::swap(s->image, image);
  // A buffer not used yet is empty: the caller's next frame needs the same size and AOV layers.
  if (image.width != s->image.width || image.height != s->image.height || image.aovs.any() != s->image.aovs.any())
    image = FrameImage::like(s->image);
  s->files = files;
  s->metadata = std::move(metadata);
  s->write_ms = 0.0;
  s->finished = Stopwatch::Clock::now();
  s->jobs_left = 0;
  if (!files.exr.empty()) jobs_.push_back({s, false}), ++s->jobs_left;
  if (!files.png.empty() && encoder_) jobs_.push_back({s, true}), ++s->jobs_left;
  in_flight_.push_back(s);
  lock.unlock();
  job_ready_.notify_all();
  return done;
}

std::vector<WriteDone> FrameWriter::wait() {
  std::unique_lock lock(mutex_);
  job_done_.wait(lock, [&] { return std::all_of(in_flight_.begin(), in_flight_.end(), [](Slot* s) { return s->jobs_left == 0; }); });
  return collect_locked();
}

}  // namespace skyrender
