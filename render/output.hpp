#pragma once
// Frames to files: PNG (stb_image_write), numbered PNG sequences, and movies
// (render/movie.hpp: an encoder thread feeding ffmpeg).
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/context.hpp"
#include "render/movie.hpp"
#include "render/output_error.hpp"

namespace adl::render {

// Writes an RGBA image as PNG, atomically (io::write_file_atomically: a failure leaves the
// previous file and no temporary); throws OutputError naming the file when it cannot.
void write_png(const std::string& path, const Image& image);

// DIR/frame_00000.png, DIR/frame_00001.png, ... (DIR is created). PNG compression is
// the slow part (stb: about 50 ms a 1280x720 frame), so frames are compressed by worker
// threads while the caller renders the next ones; the files do not depend on them.
class PngSequence {
 public:
  explicit PngSequence(std::string dir, std::string prefix = "frame_", int threads = 0);
  ~PngSequence();  // waits for the frames in flight (errors are dropped: call finish())
  PngSequence(const PngSequence&) = delete;
  PngSequence& operator=(const PngSequence&) = delete;

  // Queues the next frame (a copy) and returns its path; throws OutputError when an
  // earlier frame could not be written.
  std::string write(const Image& image);
  // Waits until every queued frame is on disk; throws OutputError on the first failure.
  void finish();
  int count() const { return count_; }

 private:
  struct Job {
    std::string path;
    Image image;
  };
  void work();
  void rethrow_error();
  std::string dir_, prefix_;
  int count_ = 0;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  size_t busy_ = 0, queue_limit_ = 2;
  bool stopping_ = false;
  std::string error_;
  std::vector<std::thread> workers_;
};

}  // namespace adl::render
