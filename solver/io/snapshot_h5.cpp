#include "solver/io/snapshot_h5.hpp"

#include <cstdio>
#include <stdexcept>

#include <unistd.h>

#include "solver/io/hdf5_file.hpp"

namespace adl::io {

namespace {
void write_snapshot_to(const std::string& path, const Snapshot& snap) {
  H5Writer h5(path);
  h5.provenance(snap.params, snap.command_line, snap.scene);
  h5.attribute("/provenance", "kind", std::string("snapshot"));
  h5.group("/state");
  h5.attribute("/state", "solver", snap.state.solver);
  h5.attribute("/state", "units", snap.state.units);
  for (const auto& [name, value] : snap.state.scalars) h5.attribute("/state", name, value);
  for (const auto& [name, data] : snap.state.arrays)
    h5.dataset("/state/" + name, data, snap.state.units, "state array for an exact restart");
  h5.group("/log");
  for (size_t i = 0; i < snap.log.size(); ++i) {
    char key[32];
    std::snprintf(key, sizeof key, "%04zu", i);
    char t[48];
    std::snprintf(t, sizeof t, "t~=%.9g: ", snap.log[i].t_tilde);
    h5.attribute("/log", key, std::string(t) + snap.log[i].text);
  }
}
}  // namespace

// Atomic: written under a temporary name in the same folder, then renamed, so a run
// killed while writing never leaves a corrupt snapshot under the final name.
void write_snapshot(const std::string& path, const Snapshot& snap) {
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  try {
    write_snapshot_to(tmp, snap);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot move the snapshot into place as '" + path + "'");
  }
}

Snapshot read_snapshot(const std::string& path) {
  H5Reader h5(path);
  if (!h5.exists("/state") || !h5.has_attribute("/state", "solver"))
    throw std::runtime_error("HDF5 file '" + path + "' is not an adlayer snapshot (no /state)");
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
  if (h5.has_attribute("/provenance", "scene")) s.scene = h5.attribute_string("/provenance", "scene");
  if (h5.has_attribute("/provenance", "command_line"))
    s.command_line = h5.attribute_string("/provenance", "command_line");
  if (h5.exists("/log"))
    for (const auto& key : h5.attribute_names("/log")) {
      const std::string entry = h5.attribute_string("/log", key);
      const size_t colon = entry.find(": ");
      double t = 0;
      if (entry.rfind("t~=", 0) == 0 && colon != std::string::npos) t = std::stod(entry.substr(3, colon - 3));
      s.log.push_back({t, colon == std::string::npos ? entry : entry.substr(colon + 2)});
    }
  return s;
}

}  // namespace adl::io
