#pragma once
// Self-describing HDF5 output: every dataset carries a "unit" attribute and a
// "description"; files carry the program version, the command line and the
// full parameter table (group /parameters, one attribute per parameter with
// its unit). Thin layer over the HDF5 C++ API (Debian libhdf5-dev).
#include <H5Cpp.h>

#include <string>
#include <vector>

#include "solver/core/params.hpp"
#include "solver/io/quantities.hpp"

namespace adl::io {

// /provenance/layout_version of the files this build writes (docs/file-format.md): 2 is the
// self-describing layout (every dataset with unit, si_unit, to_si, description; integer ids
// and flags; time groups t_0000, t_0001, ...); files without the attribute are layout 1.
inline constexpr long long kLayoutVersion = 2;

// The file is built in memory (HDF5's core driver, no backing store) and reaches the disk
// only in commit(), through write_file_atomically: a full disk, an I/O error or a kill
// leaves the previous file (or none), never a partial one under the final name, and HDF5
// itself never meets a disk error. Every HDF5 error is a std::runtime_error naming the file
// and the object.
class H5Writer {
 public:
  // Starts the file in memory; nothing is written to `path` until commit().
  explicit H5Writer(const std::string& path);
  ~H5Writer();  // without commit(): discarded, the file on disk left as it was
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;
  // Writes the file atomically (temporary, checked write and close, rename); throws naming it.
  void commit();
  // Creates the group (and parents) if missing.
  void group(const std::string& path);
  void dataset(const std::string& path, const std::vector<double>& data, const std::string& unit,
               const std::string& description);
  void dataset_int(const std::string& path, const std::vector<int>& data,
                   const std::string& description);
  // The self-describing form: unit, si_unit, to_si and description attributes.
  void dataset(const std::string& path, const std::vector<double>& data, const Quantity& q);
  // 64-bit integers (ids, counts) with the four attributes.
  void dataset_int64(const std::string& path, const std::vector<long long>& data, const Quantity& q);
  // Small integer codes with their meanings in the CF style: flag_values (the codes) and
  // flag_meanings (space-separated, one word per code) besides the four attributes.
  void dataset_flags(const std::string& path, const std::vector<int>& data,
                     const std::vector<std::string>& meanings, const std::string& description);
  void attribute(const std::string& object, const std::string& name, double value);
  void attribute_int(const std::string& object, const std::string& name, long long value);
  void attribute_ints(const std::string& object, const std::string& name, const std::vector<int>& values);
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  // /provenance: version, command line, layout_version, scene; /parameters: the whole table.
  void provenance(const Params& params, const std::string& command_line,
                  const std::string& scene = "");
  // A dataset of strings (fixed length: the longest + 1, null-terminated); an empty description: none.
  void dataset_strings(const std::string& path, const std::vector<std::string>& data,
                       const std::string& description);
  // A group of one output time: <parent>/t_<index>, zero-padded to sort (t_0000 ... for up to
  // 10^4 times, wider beyond), attributes t_tilde, t_yr and time_label (the <T> of the CSV names).
  std::string time_group(const std::string& parent, size_t index, size_t count, double t_tilde,
                         double t_yr);
  H5::H5File& file() { return file_; }
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  H5::H5File file_;
  std::string path_;
  bool open_ = false;
};

// Reading back what H5Writer wrote; every failure is a std::runtime_error naming the file
// and the object (a corrupt or foreign file gives a message, not a crash).
class H5Reader {
 public:
  explicit H5Reader(const std::string& path);
  bool exists(const std::string& object_path) const;
  // Refuses (naming it) a dataset whose extent needs more bytes than the file holds.
  std::vector<double> dataset(const std::string& path) const;
  std::vector<std::string> dataset_strings(const std::string& path) const;
  bool is_dataset(const std::string& path) const;
  // A one-dimensional numeric dataset's length and element type (for the XDMF sidecars).
  struct DatasetInfo {
    size_t size = 0;
    bool integer = false;
    size_t bytes = 0;  // per element
  };
  DatasetInfo dataset_info(const std::string& path) const;
  double attribute_double(const std::string& object, const std::string& name) const;
  std::string attribute_string(const std::string& object, const std::string& name) const;
  bool has_attribute(const std::string& object, const std::string& name) const;
  std::vector<std::string> attribute_names(const std::string& object) const;
  std::vector<std::string> children(const std::string& group) const;
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  hsize_t checked_extent(H5::DataSet& ds, const std::string& p) const;
  mutable H5::H5File file_;
  std::string path_;
  unsigned long long file_bytes_ = 0;
};

}  // namespace adl::io
