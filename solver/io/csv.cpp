#include "solver/io/csv.hpp"

#include "solver/io/atomic_file.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace adl::io {

namespace {
// The text is built in memory and written by write_file_atomically (temporary, checked
// write and close, rename): a full disk leaves the previous file, not a truncated one.
std::ostringstream text_buffer() {
  std::ostringstream f;
  f.precision(10);
  return f;
}
}  // namespace

std::string time_label(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", t);
  return buf;
}

std::string time_index(size_t index, size_t count) {
  int width = 4;
  for (size_t n = 10000; n < count; n *= 10) ++width;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*zu", width, index);
  return buf;
}

void write_profile_csv(const std::string& path, const Profile& p, const TildeUnits& u) {
  auto f = text_buffer();
  f << "# t_tilde=" << p.t_tilde << " t_yr=" << p.t_tilde * u.time / si::yr << "\n";
  f << "z_tilde,sigma_tilde,rho_tilde,B_tilde,vd_tilde,v_tilde,z_AU,rho_kg_m3,B_nT,vd_m_s,v_m_s";
  for (const auto& [name, data] : p.extra) f << ',' << name;
  f << '\n';
  for (size_t i = 0; i < p.size(); ++i) {
    const double sigma = i < p.sigma.size() ? p.sigma[i] : 0.0;
    const double v = i < p.v.size() ? p.v[i] : 0.0;
    f << p.z[i] << ',' << sigma << ',' << p.rho[i] << ',' << p.B[i] << ',' << p.vd[i] << ',' << v
      << ',' << p.z[i] * u.length / si::AU << ',' << p.rho[i] * u.density << ','
      << p.B[i] * u.B * 1e9 << ',' << p.vd[i] * u.vd << ',' << v * u.velocity;
    for (const auto& [name, data] : p.extra) f << ',' << (i < data.size() ? data[i] : 0.0);
    f << '\n';
  }
  write_file_atomically(path, f.str());
}

void write_table_csv(const std::string& path, const Table& t) {
  auto f = text_buffer();
  for (size_t c = 0; c < t.columns.size(); ++c) f << (c ? "," : "") << t.columns[c];
  f << '\n';
  for (const auto& row : t.rows) {
    for (size_t c = 0; c < row.size(); ++c) f << (c ? "," : "") << row[c];
    f << '\n';
  }
  write_file_atomically(path, f.str());
}

Table read_table_csv(const std::string& path, std::string* first_comment) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read '" + path + "'");
  Table t;
  std::string line;
  size_t lineno = 0;
  while (std::getline(f, line)) {
    ++lineno;
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (first_comment && first_comment->empty()) *first_comment = line;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw std::runtime_error("'" + path + "' line " + std::to_string(lineno) + ": expected " +
                               std::to_string(t.columns.size()) + " columns, found " +
                               std::to_string(cells.size()));
    std::vector<double> row;
    for (const auto& c : cells) {
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (end == c.c_str() || *end != '\0')
        throw std::runtime_error("'" + path + "' line " + std::to_string(lineno) +
                                 ": not a number: '" + c + "'");
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  if (t.columns.empty()) throw std::runtime_error("'" + path + "' has no header row");
  return t;
}

const std::vector<double> column(const Table& t, const std::string& name) {
  for (size_t c = 0; c < t.columns.size(); ++c)
    if (t.columns[c] == name) {
      std::vector<double> out;
      out.reserve(t.rows.size());
      for (const auto& r : t.rows) out.push_back(r[c]);
      return out;
    }
  std::string have;
  for (const auto& c : t.columns) have += (have.empty() ? "" : ", ") + c;
  throw std::runtime_error("no column '" + name + "' (columns: " + have + ")");
}

}  // namespace adl::io
