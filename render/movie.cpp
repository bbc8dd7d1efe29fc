#include "render/movie.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>

#include "solver/io/atomic_file.hpp"

extern char** environ;

namespace adl::render {

namespace {
// Writes all of `bytes` into the pipe; "" or the system's reason.
std::string write_all(int fd, const std::vector<uint8_t>& bytes) {
  const uint8_t* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return std::strerror(n < 0 ? errno : EIO);
    p += n;
    left -= size_t(n);
  }
  return "";
}

// RGBA (rows top first) to planar YUV 4:2:0, BT.709 limited range (the output is tagged so),
// 8-bit fixed point; an odd width or height is padded by repeating the last column or row.
// Plain loops over contiguous pixels: about 2 ms a 1280x720 frame.
void rgba_to_yuv420(const uint8_t* rgba, int w, int h, std::vector<uint8_t>& out) {
  const int W = (w + 1) & ~1, H = (h + 1) & ~1;
  out.resize(size_t(W) * H * 3 / 2);
  uint8_t* Y = out.data();
  uint8_t* U = Y + size_t(W) * H;
  uint8_t* V = U + size_t(W / 2) * (H / 2);
  for (int y = 0; y < H; ++y) {
    const uint8_t* p = rgba + size_t(std::min(y, h - 1)) * w * 4;
    uint8_t* out_row = Y + size_t(y) * W;
    for (int x = 0; x < w; ++x)
      out_row[x] = uint8_t(((47 * p[4 * x] + 157 * p[4 * x + 1] + 16 * p[4 * x + 2] + 128) >> 8) + 16);
    if (W > w) out_row[w] = out_row[w - 1];
  }
  const int full_blocks = w / 2;  // blocks with two columns of their own
  for (int by = 0; by < H / 2; ++by) {
    const uint8_t* p0 = rgba + size_t(std::min(2 * by, h - 1)) * w * 4;
    const uint8_t* p1 = rgba + size_t(std::min(2 * by + 1, h - 1)) * w * 4;
    uint8_t* u = U + size_t(by) * (W / 2);
    uint8_t* v = V + size_t(by) * (W / 2);
    auto chroma = [&](int bx, int r, int g, int b) {  // of the 2x2 block's sums
      u[bx] = uint8_t(((-26 * r - 86 * g + 112 * b + 512) >> 10) + 128);
      v[bx] = uint8_t(((112 * r - 102 * g - 10 * b + 512) >> 10) + 128);
    };
    for (int bx = 0; bx < full_blocks; ++bx) {
      const int i = 8 * bx;
      chroma(bx, p0[i] + p0[i + 4] + p1[i] + p1[i + 4], p0[i + 1] + p0[i + 5] + p1[i + 1] + p1[i + 5],
             p0[i + 2] + p0[i + 6] + p1[i + 2] + p1[i + 6]);
    }
    if (W > w) {  // the padded last column: its pixel twice
      const int i = 4 * (w - 1);
      chroma(full_blocks, 2 * (p0[i] + p1[i]), 2 * (p0[i + 1] + p1[i + 1]), 2 * (p0[i + 2] + p1[i + 2]));
    }
  }
}

// An unlinked temporary file for ffmpeg's stderr (read back for the error message).
int open_message_file() {
  const char* dir = std::getenv("TMPDIR");
  std::string name = std::string(dir && *dir ? dir : "/tmp") + "/adlayer-ffmpeg-XXXXXX";
  const int fd = mkstemp(name.data());
  if (fd < 0) return -1;
  unlink(name.c_str());
  fcntl(fd, F_SETFD, FD_CLOEXEC);
  return fd;
}
}  // namespace

MovieWriter::MovieWriter(const std::string& path, int width, int height, const MovieOptions& options)
    : path_(path), width_(width), height_(height),
      queue_limit_(size_t(std::max(1, options.queue_frames))) {
  const std::string ffmpeg = find_executable(options.ffmpeg);
  if (ffmpeg.empty())
    throw OutputError("cannot write movie '" + path + "': '" + options.ffmpeg +
                      "' was not found on PATH; install it (Debian: apt-get install ffmpeg) "
                      "or write PNG frames with --frames DIR instead");
  // yuv420p needs even sizes: an odd one is padded (rgba_to_yuv420)
  const std::string size = std::to_string((width + 1) & ~1) + "x" + std::to_string((height + 1) & ~1);
  const std::string fps = std::to_string(std::max(1, options.fps));
  std::vector<std::string> args = {ffmpeg, "-nostdin", "-y", "-loglevel", "error",
                                   "-f", "rawvideo", "-pix_fmt", "yuv420p", "-s", size,
                                   "-r", fps, "-i", "-", "-c:v", "libx264",
                                   "-preset", options.preset, "-pix_fmt", "yuv420p",
                                   "-colorspace", "bt709", "-color_primaries", "bt709",
                                   "-color_trc", "bt709", "-color_range", "tv"};
  file_ = std::make_unique<io::AtomicFile>(path, true);  // ffmpeg picks the format by name
  args.push_back(file_->temp_path());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw OutputError("cannot open a pipe to ffmpeg: " + std::string(std::strerror(errno)));
  stderr_fd_ = open_message_file();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  if (stderr_fd_ >= 0) posix_spawn_file_actions_adddup2(&actions, stderr_fd_, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (rc != 0) {
    close(fds[1]);
    if (stderr_fd_ >= 0) close(stderr_fd_);
    throw OutputError("cannot start '" + ffmpeg + "': " + std::strerror(rc));
  }
  pid_ = pid;
  pipe_fd_ = fds[1];
  // A frame is 1.4 MB at 1280x720: a 1 MB pipe (the unprivileged limit; 64 kB by default)
  // takes it in two writes instead of 22 wake-ups of ffmpeg. Best effort.
  fcntl(pipe_fd_, F_SETPIPE_SZ, 1 << 20);
  encoder_ = std::thread([this] { encode(); });
}

MovieWriter::~MovieWriter() {
  if (pid_ < 0) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (error_.empty()) error_ = "abandoned";  // the encoder drops what is left
  }
  kill(pid_, SIGKILL);  // a write in flight fails at once
  stop_encoder();
  wait_for_ffmpeg();
  if (stderr_fd_ >= 0) close(stderr_fd_);
  // ~AtomicFile removes the temporary
}

void MovieWriter::encode() {
  // A dead ffmpeg must give EPIPE here, not SIGPIPE: blocked in this thread only (the
  // signal a write raises is this thread's, and is dropped when the thread ends).
  sigset_t pipe_signal;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, nullptr);
  std::vector<uint8_t> yuv;
  std::unique_lock<std::mutex> lock(mutex_);
  for (int written = 0;;) {
    changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
    if (queue_.empty()) return;
    std::vector<uint8_t> frame = std::move(queue_.front());
    queue_.pop_front();
    const bool failed = !error_.empty();
    lock.unlock();
    std::string failure;
    if (!failed) {  // converted here, in parallel with the caller: 2.6x fewer bytes to pipe
      rgba_to_yuv420(frame.data(), width_, height_, yuv);
      failure = write_all(pipe_fd_, yuv);
    }
    lock.lock();
    if (!failure.empty() && error_.empty())
      error_ = "it stopped reading after " + std::to_string(written) + " frames: " + failure;
    ++written;
    spare_.push_back(std::move(frame));
    changed_.notify_all();
  }
}

void MovieWriter::add(const Image& image) {
  if (image.width != width_ || image.height != height_ ||
      image.rgba.size() != size_t(width_) * size_t(height_) * 4)
    throw OutputError("movie '" + path_ + "': frame size differs from the movie's");
  std::unique_lock<std::mutex> lock(mutex_);
  if (pid_ < 0 || closing_) throw OutputError("movie '" + path_ + "' is already finished");
  const auto start = std::chrono::steady_clock::now();
  changed_.wait(lock, [&] { return !error_.empty() || !spare_.empty() || buffers_ < queue_limit_; });
  wait_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!error_.empty()) throw OutputError("movie '" + path_ + "': " + error_);
  std::vector<uint8_t> buffer;
  if (!spare_.empty()) {
    buffer = std::move(spare_.back());
    spare_.pop_back();
  } else {
    ++buffers_;
  }
  lock.unlock();
  buffer.assign(image.rgba.begin(), image.rgba.end());  // the copy outside the lock
  lock.lock();
  queue_.push_back(std::move(buffer));
  ++frames_;
  changed_.notify_all();
}

void MovieWriter::stop_encoder() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (encoder_.joinable()) encoder_.join();
  if (pipe_fd_ >= 0) close(pipe_fd_);  // ffmpeg sees the end of its input
  pipe_fd_ = -1;
}

int MovieWriter::wait_for_ffmpeg() {
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string MovieWriter::ffmpeg_messages() const {
  if (stderr_fd_ < 0) return "";
  const off_t size = lseek(stderr_fd_, 0, SEEK_END);
  if (size <= 0) return "";
  const off_t from = std::max<off_t>(0, size - 600);  // the last lines are the reason
  std::string text(size_t(size - from), '\0');
  const ssize_t n = pread(stderr_fd_, text.data(), text.size(), from);
  if (n <= 0) return "";
  text.resize(size_t(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

void MovieWriter::finish() {
  if (pid_ < 0) return;
  stop_encoder();
  const int status = wait_for_ffmpeg();
  const std::string messages = ffmpeg_messages();
  if (stderr_fd_ >= 0) close(stderr_fd_);
  stderr_fd_ = -1;
  auto file = std::move(file_);
  if (status != 0 || !error_.empty()) {
    std::string why = status == -1 ? "ffmpeg was killed" : "ffmpeg exited with status " + std::to_string(status);
    if (!messages.empty()) why += ": " + messages;
    if (!error_.empty()) why += " (" + error_ + ")";
    file->discard();
    throw OutputError("movie '" + path_ + "': " + why);
  }
  try {
    file->commit();
  } catch (const std::runtime_error& e) {
    throw OutputError(std::string("movie: ") + e.what());
  }
}

}  // namespace adl::render
