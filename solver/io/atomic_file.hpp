#pragma once
// "Write to a temporary, then commit by rename": every file adlayer writes (CSV, HDF5,
// PNG, movies) goes through here, so a full disk, an I/O error or a kill -9 never leaves a
// partial file under the final name. The temporary lives in the same folder (a rename
// within one file system is atomic) and is named after the writing process:
// <name>.tmp-<pid> (a movie: <stem>.tmp-<pid><ext>, so that ffmpeg sees the container).
// The first write into a folder removes the temporaries of processes that are gone.
#include <cstddef>
#include <string>

namespace adl::io {

class AtomicFile {
 public:
  // keep_extension: the temporary ends with path's extension (for programs such as ffmpeg
  // that choose the format by name). Removes stale temporaries in path's folder (once per
  // folder and process).
  explicit AtomicFile(std::string path, bool keep_extension = false);
  ~AtomicFile();  // removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }
  // Flushes the temporary to disk (fsync) and renames it to path(); on failure removes the
  // temporary and throws std::runtime_error naming path().
  void commit();
  void discard();  // removes the temporary now

 private:
  std::string path_, temp_;
  bool done_ = false;
};

// Writes `size` bytes to `path` atomically (temporary, checked write, fsync, checked close,
// rename). Throws std::runtime_error naming path and the system's reason; the previous file
// under path is left as it was and no temporary remains.
void write_file_atomically(const std::string& path, const void* data, std::size_t size);
inline void write_file_atomically(const std::string& path, const std::string& bytes) {
  write_file_atomically(path, bytes.data(), bytes.size());
}

// The temporary name of `path` for process `pid` (see above).
std::string temporary_name(const std::string& path, long pid, bool keep_extension = false);
// Removes DIR's files named like a temporary of a process that no longer exists (the
// process's own and those of live processes are kept); returns how many were removed.
int remove_stale_temporaries(const std::string& dir);

}  // namespace adl::io
