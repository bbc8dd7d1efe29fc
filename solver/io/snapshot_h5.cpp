#include "solver/io/snapshot_h5.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "solver/io/hdf5_file.hpp"
#include "solver/io/quantities.hpp"

namespace adl::io {

namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Whole numbers that a double holds exactly (|x| <= 2^53): stored as integers bit-for-bit.
bool all_whole(const std::vector<double>& v, double lo, double hi) {
  for (double x : v)
    if (!(x >= lo && x <= hi) || x != std::floor(x)) return false;
  return true;
}

// Flags and ids as integers (flags with their meanings) when they are whole numbers, as the
// solver writes them; anything else (a forged state) as doubles, so that restore() sees
// exactly what it was given and refuses it with its own message.
void write_state_array(H5Writer& h5, const std::string& path, const std::vector<double>& data,
                       const Quantity& q) {
  constexpr double k2p53 = 9007199254740992.0;
  if (ends_with(path, "_flag") && all_whole(data, 0, double(kFlagMeanings.size() - 1))) {
    h5.dataset_flags(path, std::vector<int>(data.begin(), data.end()), kFlagMeanings, q.description);
  } else if ((ends_with(path, "_id") || ends_with(path, "_ids")) && all_whole(data, -k2p53, k2p53)) {
    h5.dataset_int64(path, std::vector<long long>(data.begin(), data.end()), q);
  } else {
    h5.dataset(path, data, q);
  }
}
}  // namespace

// Atomic: H5Writer builds the file in memory and commit() writes it under a temporary name
// in the same folder and renames it, so neither a full disk nor a run killed while writing
// leaves a corrupt snapshot under the final name (the previous one stays).
void write_snapshot(const std::string& path, const Snapshot& snap) {
  H5Writer h5(path);
  h5.provenance(snap.params, snap.command_line, snap.scene);
  h5.attribute("/provenance", "kind", std::string("snapshot"));
  h5.attribute("/provenance", "solver", snap.state.solver);
  h5.group("/state");
  h5.attribute("/state", "solver", snap.state.solver);
  h5.attribute("/state", "units", snap.state.units);
  for (const auto& [name, value] : snap.state.scalars) h5.attribute("/state", name, value);
  const TildeUnits u = snap.params.tilde_units();
  for (const auto& [name, data] : snap.state.arrays)
    write_state_array(h5, "/state/" + name, data,
                      state_quantity(snap.state.solver, name, snap.state.units, u));
  if (snap.clock) {  // the clock's time unit and the speeds made of it (docs/file-format.md)
    h5.group("/clock");
    h5.attribute("/clock", "description", std::string("units of the run's t~ clock: the start's "
                                                      "(a mid-run change of ion_c keeps them)"));
    h5.attribute("/clock", "time_s", snap.clock->time);
    h5.attribute("/clock", "velocity_m_s", snap.clock->velocity);
    h5.attribute("/clock", "vd_m_s", snap.clock->vd);
    h5.attribute("/clock", "t_tilde", snap.t_tilde);
    h5.attribute("/clock", "t_yr", snap.t_tilde * snap.clock->time / si::yr);
  }
  // The log as one dataset of strings (one attribute per entry made writing quadratic in
  // its length); an empty log is no /log at all.
  if (!snap.log.empty()) {
    std::vector<std::string> entries;
    entries.reserve(snap.log.size());
    for (const auto& e : snap.log) {
      char t[48];
      std::snprintf(t, sizeof t, "t~=%.9g: ", e.t_tilde);
      entries.push_back(std::string(t) + e.text);
    }
    h5.dataset_strings("/log", entries, "");  // "t~=<time>: <text>" (docs/file-format.md)
  }
  h5.commit();
}

namespace {
// "t~=<time>: <text>" (an entry without the prefix is kept whole, at t~ = 0).
LogEntry parse_log_entry(const std::string& path, const std::string& where, const std::string& entry) {
  const size_t colon = entry.find(": ");
  if (entry.rfind("t~=", 0) != 0 || colon == std::string::npos) return {0.0, entry};
  const std::string number = entry.substr(3, colon - 3);
  char* end = nullptr;
  const double t = std::strtod(number.c_str(), &end);
  if (number.empty() || end != number.c_str() + number.size() || !std::isfinite(t))
    throw std::runtime_error("snapshot '" + path + "': " + where + " has a bad time '" + number + "'");
  return {t, entry.substr(colon + 2)};
}
}  // namespace

namespace {
// fd.h5, grid.h5 and sph.h5 (and the sph.h5 of layout 1, whose groups were /snapshots/t_<T>)
// are outputs at the output times, not states a solver can continue from: say so.
void refuse_other_outputs(const H5Reader& h5) {
  if (h5.exists("/state")) return;
  std::string kind;
  if (h5.has_attribute("/provenance", "kind")) kind = h5.attribute_string("/provenance", "kind");
  else if (h5.exists("/snapshots")) kind = "particles";
  else if (h5.exists("/profiles")) kind = "profiles";
  if (kind != "particles" && kind != "profiles") return;
  const std::string solver =
      h5.has_attribute("/provenance", "solver") ? h5.attribute_string("/provenance", "solver") : "";
  throw std::runtime_error("HDF5 file '" + h5.path() + "' is not an adlayer snapshot: it is the " +
                           kind + " output of adlayer " + solver + " at its output times; restore() "
                           "and --restart take the files that snapshot() writes in a scene or the "
                           "console (docs/file-format.md)");
}
}  // namespace

Snapshot read_snapshot(const std::string& path) {
  H5Reader h5(path);
  refuse_other_outputs(h5);
  if (!h5.exists("/state") || !h5.has_attribute("/state", "solver"))
    throw std::runtime_error("HDF5 file '" + path + "' is not an adlayer snapshot (no /state)");
  if (h5.is_dataset("/state"))
    throw std::runtime_error("HDF5 file '" + path + "' is not an adlayer snapshot (/state is not a group)");
  Snapshot s;
  s.state.solver = h5.attribute_string("/state", "solver");
  if (h5.has_attribute("/state", "units")) s.state.units = h5.attribute_string("/state", "units");
  for (const auto& name : h5.attribute_names("/state"))
    if (name != "solver" && name != "units")
      s.state.scalars.emplace_back(name, h5.attribute_double("/state", name));
  for (const auto& name : h5.children("/state"))
    s.state.arrays.emplace_back(name, h5.dataset("/state/" + name));
  // Parameters: every entry of the table present in the file is restored (validated).
  for (const auto& spec : param_table()) {
    if (!h5.has_attribute("/parameters", spec.name)) continue;  // newer table: keep default
    try {
      if (spec.kind == ParamKind::Choice)
        s.params.set(spec.name, h5.attribute_string("/parameters", spec.name));
      else
        s.params.set(spec.name, h5.attribute_double("/parameters", spec.name));
    } catch (const ParamError& e) {
      throw std::runtime_error("snapshot '" + path + "': " + e.what());
    }
  }
  if (h5.exists("/clock") && h5.has_attribute("/clock", "time_s")) {
    TildeUnits c = s.params.tilde_units();
    const char* names[] = {"time_s", "velocity_m_s", "vd_m_s"};
    double* fields[] = {&c.time, &c.velocity, &c.vd};
    for (int i = 0; i < 3; ++i) {
      const double v = h5.has_attribute("/clock", names[i]) ? h5.attribute_double("/clock", names[i]) : NAN;
      if (!std::isfinite(v) || v <= 0)
        throw std::runtime_error("snapshot '" + path + "': /clock " + names[i] +
                                 " is not a positive finite number (corrupt file?)");
      *fields[i] = v;
    }
    s.clock = c;
  }
  if (h5.has_attribute("/provenance", "scene")) s.scene = h5.attribute_string("/provenance", "scene");
  if (h5.has_attribute("/provenance", "command_line"))
    s.command_line = h5.attribute_string("/provenance", "command_line");
  if (h5.is_dataset("/log")) {
    const std::vector<std::string> entries = h5.dataset_strings("/log");
    for (size_t i = 0; i < entries.size(); ++i)
      s.log.push_back(parse_log_entry(path, "/log entry " + std::to_string(i), entries[i]));
  } else if (h5.exists("/log")) {  // files before the dataset: one attribute per entry
    for (const auto& key : h5.attribute_names("/log"))
      s.log.push_back(parse_log_entry(path, "/log attribute '" + key + "'",
                                      h5.attribute_string("/log", key)));
  }
  return s;
}

}  // namespace adl::io
