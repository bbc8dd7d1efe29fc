#include "solver/io/atomic_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <stdexcept>

namespace adl::io {

namespace {
std::string folder_of(const std::string& path) {
  const size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// ".tmp-<digits>" at `at` in name, optionally followed by one extension; the pid or -1.
long temporary_pid(const std::string& name) {
  const size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return -1;
  size_t k = at + 5, digits = 0;
  long pid = 0;
  while (k < name.size() && name[k] >= '0' && name[k] <= '9' && digits < 10) {
    pid = pid * 10 + (name[k] - '0');
    ++k, ++digits;
  }
  if (digits == 0 || pid <= 0) return -1;
  if (k == name.size()) return pid;
  if (name[k] != '.') return -1;  // an extension: letters and digits only
  for (size_t e = k + 1; e < name.size(); ++e)
    if (!std::isalnum(static_cast<unsigned char>(name[e]))) return -1;
  return k + 1 < name.size() ? pid : -1;
}

void clean_folder_once(const std::string& dir) {
  static std::mutex mutex;
  static std::set<std::string> done;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!done.insert(dir).second) return;
  }
  remove_stale_temporaries(dir);
}

[[noreturn]] void fail(const std::string& path, const std::string& what, int err) {
  throw std::runtime_error("cannot write '" + path + "': " + what +
                           (err ? std::string(": ") + std::strerror(err) : std::string()));
}
}  // namespace

std::string temporary_name(const std::string& path, long pid, bool keep_extension) {
  const std::string tag = ".tmp-" + std::to_string(pid);
  if (keep_extension) {
    const size_t slash = path.rfind('/');
    const size_t dot = path.rfind('.');
    if (dot != std::string::npos && (slash == std::string::npos || dot > slash + 1))
      return path.substr(0, dot) + tag + path.substr(dot);
  }
  return path + tag;
}

int remove_stale_temporaries(const std::string& dir) {
  DIR* d = opendir(dir.c_str());
  if (!d) return 0;
  int removed = 0;
  const long self = long(::getpid());
  while (const dirent* e = readdir(d)) {
    const std::string name = e->d_name;
    const long pid = temporary_pid(name);
    if (pid < 0 || pid == self) continue;
    if (::kill(pid_t(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to ask)
    const std::string full = dir + "/" + name;
    struct stat st;
    if (lstat(full.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    if (::unlink(full.c_str()) == 0) ++removed;
  }
  closedir(d);
  return removed;
}

AtomicFile::AtomicFile(std::string path, bool keep_extension)
    : path_(std::move(path)), temp_(temporary_name(path_, long(::getpid()), keep_extension)) {
  clean_folder_once(folder_of(path_));
  ::unlink(temp_.c_str());  // a leftover of this process (an earlier failure)
}

AtomicFile::~AtomicFile() {
  if (!done_) ::unlink(temp_.c_str());
}

void AtomicFile::discard() {
  if (!done_) ::unlink(temp_.c_str());
  done_ = true;
}

void AtomicFile::commit() {
  if (done_) throw std::logic_error("AtomicFile: '" + path_ + "' committed twice");
  // fsync of what another program (ffmpeg) wrote: open it again
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) {
    const int err = errno;
    if (fd >= 0) ::close(fd);
    discard();
    fail(path_, "the temporary '" + temp_ + "' could not be flushed", err);
  }
  ::close(fd);
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    discard();
    fail(path_, "cannot move the temporary into place", err);
  }
  done_ = true;
}

void write_file_atomically(const std::string& path, const void* data, std::size_t size) {
  AtomicFile file(path);
  const int fd = ::open(file.temp_path().c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) fail(path, "check that the folder exists and is writable", errno);
  const char* p = static_cast<const char*>(data);
  std::size_t left = size;
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      ::close(fd);
      fail(path, "write failed after " + std::to_string(size - left) + " of " +
                     std::to_string(size) + " bytes", err);  // ~AtomicFile removes the temporary
    }
    p += n;
    left -= std::size_t(n);
  }
  if (::close(fd) != 0) fail(path, "closing failed", errno);
  file.commit();
}

}  // namespace adl::io
