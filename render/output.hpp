#pragma once
// Frames to files: PNG (stb_image_write), numbered PNG sequences, and movies through
// an ffmpeg pipe (raw RGBA frames on its standard input, H.264 out).
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "render/context.hpp"

namespace adl::io {
class AtomicFile;
}

namespace adl::render {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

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

// The full path of an executable found on PATH (or name itself when it contains a
// '/' and is executable); empty when there is none.
std::string find_executable(const std::string& name);

struct MovieOptions {
  int fps = 10;
  std::string ffmpeg = "ffmpeg";  // program name or path
};

// A movie written by ffmpeg (libx264, yuv420p) to a temporary <stem>.tmp-<pid><ext> beside
// the path, renamed when ffmpeg exits 0 (else removed). The constructor throws OutputError
// with a message that says how to get ffmpeg when it is not installed.
class MovieWriter {
 public:
  MovieWriter(const std::string& path, int width, int height, const MovieOptions& options = {});
  ~MovieWriter();  // finishes the movie if finish() was not called (errors are dropped)
  MovieWriter(const MovieWriter&) = delete;
  MovieWriter& operator=(const MovieWriter&) = delete;

  void add(const Image& image);  // throws OutputError on a size mismatch or a broken pipe
  // Closes the pipe and waits for ffmpeg; throws OutputError when it failed.
  void finish();
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int width_, height_;
  int pipe_fd_ = -1;
  int pid_ = -1;
  int frames_ = 0;
  std::unique_ptr<io::AtomicFile> file_;  // the temporary ffmpeg writes
};

}  // namespace adl::render
