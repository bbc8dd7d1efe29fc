#pragma once
// Movies through ffmpeg: the caller hands each frame (RGBA) to MovieWriter::add, which copies
// it into one of a few recycled buffers and returns; an encoder thread writes the buffers
// into ffmpeg's standard input (raw RGBA in, H.264 out), so that the simulation and the
// rendering of the next frames overlap with the encoding. The queue is bounded (add waits
// while it is full): memory stays at MovieOptions::queue_frames frames.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/context.hpp"
#include "render/output_error.hpp"

namespace adl::io {
class AtomicFile;
}

namespace adl::render {

struct MovieOptions {
  int fps = 25;
  std::string ffmpeg = "ffmpeg";     // program name or path
  std::string preset = "veryfast";  // libx264's: at 1280x720 a third of medium's time, same size
  int queue_frames = 4;              // frames waiting for the encoder, at most
};

// A movie written by ffmpeg (libx264, yuv420p) to a temporary <stem>.tmp-<pid><ext> beside
// the path and renamed by finish() when ffmpeg exited 0; a failed ffmpeg, a broken pipe or a
// writer destroyed without finish() leaves no file under the path. The constructor throws
// OutputError with a message that says how to get ffmpeg when it is not installed.
class MovieWriter {
 public:
  MovieWriter(const std::string& path, int width, int height, const MovieOptions& options = {});
  // Without finish(): the movie is abandoned (ffmpeg stopped, the temporary removed).
  ~MovieWriter();
  MovieWriter(const MovieWriter&) = delete;
  MovieWriter& operator=(const MovieWriter&) = delete;

  // Queues a copy of the frame; waits while queue_frames frames wait for the encoder.
  // Throws OutputError on a size mismatch, or when the encoder failed (ffmpeg stopped
  // reading): finish() then gives the full message, with ffmpeg's own.
  void add(const Image& image);
  // Encodes the frames in the queue, closes the pipe and waits for ffmpeg; renames the
  // movie to its path. Throws OutputError when ffmpeg failed (its exit status and the
  // last lines it wrote on stderr) or a frame could not be written; no file is left then.
  void finish();
  int frames() const { return frames_; }  // frames added
  const std::string& path() const { return path_; }
  // Seconds add() waited for room in the queue: the encoder was the slower side.
  double wait_seconds() const { return wait_seconds_; }

 private:
  void encode();  // the encoder thread
  void stop_encoder();
  int wait_for_ffmpeg();  // its exit status (-1: killed by a signal)
  std::string ffmpeg_messages() const;
  std::string path_;
  int width_, height_;
  size_t queue_limit_;
  int pipe_fd_ = -1, stderr_fd_ = -1;
  int pid_ = -1;
  int frames_ = 0;
  double wait_seconds_ = 0;
  std::unique_ptr<io::AtomicFile> file_;  // the temporary ffmpeg writes

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<uint8_t>> queue_, spare_;  // frames to encode; recycled buffers
  size_t buffers_ = 0;                              // allocated (queued, spare or in the pipe)
  bool closing_ = false;
  std::string error_;  // the encoder's first failure
  std::thread encoder_;
};

}  // namespace adl::render
