#include "render/output.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

// libstb.so already holds the implementation: only the declarations here.
#include <stb_image_write.h>

#include "solver/io/atomic_file.hpp"

namespace adl::render {

void write_png(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.rgba.size() != size_t(image.width) * image.height * 4)
    throw OutputError("PNG '" + path + "': the image is empty or malformed");
  // Frames are opaque: RGB only, a quarter less to compress. Level 5 is stb's fastest
  // (its default 8 searches longer hash chains for 1-2 % smaller files).
  std::vector<uint8_t> rgb(size_t(image.width) * image.height * 3);
  for (size_t i = 0, j = 0; i < image.rgba.size(); i += 4, j += 3) {
    rgb[j] = image.rgba[i];
    rgb[j + 1] = image.rgba[i + 1];
    rgb[j + 2] = image.rgba[i + 2];
  }
  stbi_write_png_compression_level = 5;
  // Encoded in memory, then written atomically (temporary, checked write, rename): a full
  // disk leaves the previous file, not a truncated PNG.
  std::string png;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
  };
  if (!stbi_write_png_to_func(append, &png, image.width, image.height, 3, rgb.data(), image.width * 3))
    throw OutputError("cannot encode PNG '" + path + "'");
  try {
    io::write_file_atomically(path, png);
  } catch (const std::runtime_error& e) {
    throw OutputError(std::string("PNG: ") + e.what());
  }
}

PngSequence::PngSequence(std::string dir, std::string prefix, int threads)
    : dir_(std::move(dir)), prefix_(std::move(prefix)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (!std::filesystem::is_directory(dir_))
    throw OutputError("cannot create frame folder '" + dir_ + "': " + ec.message());
  if (threads <= 0) threads = int(std::clamp(std::thread::hardware_concurrency(), 1u, 4u));
  queue_limit_ = 2 * size_t(threads);
  for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { work(); });
}

PngSequence::~PngSequence() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (auto& t : workers_) t.join();
}

void PngSequence::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping, nothing left
    Job job = std::move(queue_.front());
    queue_.pop_front();
    ++busy_;
    lock.unlock();
    changed_.notify_all();  // room in the queue
    std::string failure;
    try {
      write_png(job.path, job.image);
    } catch (const OutputError& e) {
      failure = e.what();
    }
    lock.lock();
    --busy_;
    if (!failure.empty() && error_.empty()) error_ = failure;
    changed_.notify_all();
  }
}

void PngSequence::rethrow_error() {
  if (!error_.empty()) throw OutputError(error_);
}

std::string PngSequence::write(const Image& image) {
  char name[32];
  std::snprintf(name, sizeof name, "%05d.png", count_);
  const std::string path = dir_ + "/" + prefix_ + name;
  std::unique_lock<std::mutex> lock(mutex_);
  rethrow_error();
  changed_.wait(lock, [&] { return queue_.size() < queue_limit_; });
  queue_.push_back({path, image});
  ++count_;
  lock.unlock();
  changed_.notify_all();
  return path;
}

void PngSequence::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.empty() && busy_ == 0; });
  rethrow_error();
}

std::string find_executable(const std::string& name) {
  auto executable = [](const std::string& p) {
    struct stat st;
    return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) return executable(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + name;
    if (executable(candidate)) return candidate;
  }
  return "";
}

}  // namespace adl::render
