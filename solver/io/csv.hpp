#pragma once
// CSV output of profiles and tables. A profile file starts with a comment line
// "# t_tilde=<t~> t_yr=<years>" and a header row; columns are in tilde units
// first, then SI/astronomical units (AU, kg/m^3, nT, m/s).
#include <string>
#include <vector>

#include "solver/core/solver.hpp"
#include "solver/core/units.hpp"

namespace adl::io {

// Throws std::runtime_error naming the path if it cannot be written.
void write_profile_csv(const std::string& path, const Profile& p, const TildeUnits& u);

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};
void write_table_csv(const std::string& path, const Table& t);
// Reads a CSV written by adlayer (comment lines start with '#'); throws with the path and line.
Table read_table_csv(const std::string& path, std::string* first_comment = nullptr);
// Column by name; throws naming the file's columns if missing.
const std::vector<double> column(const Table& t, const std::string& name);

// "0.5" -> "0.5", "20" -> "20": the <T> of file names such as fd_t<T>.csv.
std::string time_label(double t_tilde);
// "0000", "0001", ...: the index of an output time among `count`, zero-padded so that names
// sort as the times do (four digits up to 10^4 times, wider beyond): t_0000 in the HDF5
// files, splash/sph_0000.csv.
std::string time_index(size_t index, size_t count);

}  // namespace adl::io
