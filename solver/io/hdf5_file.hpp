#pragma once
// Self-describing HDF5 output: every dataset carries a "unit" attribute and a
// "description"; files carry the program version, the command line and the
// full parameter table (group /parameters, one attribute per parameter with
// its unit). Thin layer over the HDF5 C++ API (Debian libhdf5-dev).
#include <H5Cpp.h>

#include <string>
#include <vector>

#include "solver/core/params.hpp"

namespace adl::io {

class H5Writer {
 public:
  // Creates (truncates) the file; throws std::runtime_error naming the path on failure.
  explicit H5Writer(const std::string& path);
  // Creates the group (and parents) if missing.
  void group(const std::string& path);
  void dataset(const std::string& path, const std::vector<double>& data, const std::string& unit,
               const std::string& description);
  void dataset_int(const std::string& path, const std::vector<int>& data,
                   const std::string& description);
  void attribute(const std::string& object, const std::string& name, double value);
  void attribute(const std::string& object, const std::string& name, const std::string& value);
  // /provenance: version, command line, scene; /parameters: the whole table.
  void provenance(const Params& params, const std::string& command_line,
                  const std::string& scene = "");
  H5::H5File& file() { return file_; }

 private:
  H5::H5File file_;
  std::string path_;
};

// Reading back what H5Writer wrote; every failure is a std::runtime_error naming the file
// and the object (a corrupt or foreign file gives a message, not a crash).
class H5Reader {
 public:
  explicit H5Reader(const std::string& path);
  bool exists(const std::string& object_path) const;
  std::vector<double> dataset(const std::string& path) const;
  double attribute_double(const std::string& object, const std::string& name) const;
  std::string attribute_string(const std::string& object, const std::string& name) const;
  bool has_attribute(const std::string& object, const std::string& name) const;
  std::vector<std::string> attribute_names(const std::string& object) const;
  std::vector<std::string> children(const std::string& group) const;
  const std::string& path() const { return path_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  mutable H5::H5File file_;
  std::string path_;
};

}  // namespace adl::io
