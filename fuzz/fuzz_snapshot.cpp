// libFuzzer target for the snapshot reader (issue 20): every input is written to a file and
// read as a snapshot (io::read_snapshot), and when it names a solver of a small size, restored
// into it. A hostile file must come back as a std::runtime_error: a crash, a hang, a sanitizer
// report, a bad_alloc or another exception is a bug. HDF5 itself is not instrumented.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include "solver/fd/fd_solver.hpp"
#include "solver/grid/grid_solver.hpp"
#include "solver/io/snapshot_h5.hpp"
#include "solver/sph/sph_solver.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/adlayer_fuzz_snapshot_" + std::to_string(::getpid()) + ".h5";
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    const adl::io::Snapshot s = adl::io::read_snapshot(path);
    const adl::Params& p = s.params;
    if (s.state.solver == "fd" && p.integer("fd_points") <= 2000) {
      adl::FdSolver f(adl::FdConfig::from(p));
      f.restore(s.state);
    } else if (s.state.solver == "grid" && p.integer("grid_points") <= 400) {
      adl::GridSolver g(adl::GridConfig::from(p));
      g.restore(s.state);
    } else if (s.state.solver == "sph" && p.integer("sph_particles") <= 300) {
      adl::sph::SphSolver sph(p);
      sph.restore(s.state);
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
