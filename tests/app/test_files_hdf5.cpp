// One self-describing HDF5 layout (issue 16, docs/file-format.md): fd.h5, grid.h5, sph.h5 and
// snapshot() files carry unit, si_unit, to_si and description on every numeric dataset, ids and
// flags as integers (flags with flag_values/flag_meanings), time groups that sort
// chronologically, and provenance. Snapshots of the previous layout (fuzz/corpus_snapshot)
// still restore; sph.h5 is refused by --restart with a message that says what it is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "solver/io/csv.hpp"
#include "solver/io/hdf5_file.hpp"
#include "solver/io/snapshot_h5.hpp"
#include "tests/run_binary.hpp"

namespace {
namespace fs = std::filesystem;
using adl::io::H5Reader;

// Every dataset below `group`, depth first.
void datasets_below(const H5Reader& h5, const std::string& group, std::vector<std::string>& out) {
  for (const auto& name : h5.children(group)) {
    const std::string p = (group == "/" ? "" : group) + "/" + name;
    if (h5.is_dataset(p)) out.push_back(p);
    else datasets_below(h5, p, out);
  }
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool is_integer_dataset(const std::string& file, const std::string& path) {
  H5::H5File f(file, H5F_ACC_RDONLY);
  return f.openDataSet(path).getTypeClass() == H5T_INTEGER;
}

// The four attributes on every numeric dataset (the text datasets, /log, are exempt), a
// to_si that is a positive number wherever si_unit is known; returns how many were checked.
int expect_self_describing(const std::string& file) {
  const H5Reader h5(file);
  std::vector<std::string> all;
  datasets_below(h5, "/", all);
  int checked = 0;
  for (const auto& d : all) {
    if (d == "/log") continue;
    for (const char* a : {"unit", "si_unit", "description"})
      EXPECT_FALSE(h5.attribute_string(d, a).empty()) << file << ": " << d << " lacks " << a;
    const double to_si = h5.attribute_double(d, "to_si");
    if (h5.attribute_string(d, "si_unit") != "unknown") {
      EXPECT_TRUE(to_si > 0 && std::isfinite(to_si)) << file << ": " << d << " to_si " << to_si;
    }
    const std::string leaf = d.substr(d.rfind('/') + 1);
    const bool flag = leaf == "flag" || ends_with(leaf, "_flag");
    if (flag || leaf == "id" || ends_with(leaf, "_id") || ends_with(leaf, "_ids")) {
      EXPECT_TRUE(is_integer_dataset(file, d)) << file << ": " << d << " is not stored as integers";
    }
    if (flag) {
      EXPECT_EQ(h5.attribute_string(d, "flag_meanings"), "cloud boundary bared envelope") << d;
    }
    ++checked;
  }
  for (const char* a : {"program", "version", "command_line", "kind"})
    EXPECT_TRUE(h5.has_attribute("/provenance", a)) << file << " lacks /provenance " << a;
  EXPECT_EQ(h5.attribute_double("/provenance", "layout_version"), double(adl::io::kLayoutVersion));
  EXPECT_TRUE(h5.has_attribute("/parameters", "alpha0")) << file;
  return checked;
}

// The time groups under `parent` in name order have increasing t_tilde; returns the times.
std::vector<double> times_in_name_order(const std::string& file, const std::string& parent) {
  const H5Reader h5(file);
  std::vector<std::string> names = h5.children(parent);
  std::sort(names.begin(), names.end());
  std::vector<double> t;
  for (const auto& n : names) t.push_back(h5.attribute_double(parent + "/" + n, "t_tilde"));
  return t;
}

adl::testing::CommandResult adlayer(const std::string& args) { return adl::testing::run_adlayer(args); }

}  // namespace

TEST(FilesHdf5, FdAndGridProfilesAreSelfDescribingAndSortByTime) {
  const fs::path dir = adl::testing::unique_temp_dir("files_hdf5_profiles");
  // 0.5 < 2 < 10 < 20: as strings "t_10" < "t_2" < "t_20" < "t_0.5" would not sort
  const auto fd = adlayer("fd --times 0.5,2,10,20 --set fd_points=200 --out " + dir.string());
  ASSERT_EQ(fd.code, 0) << fd.output;
  const auto grid = adlayer("grid --times 0.05,0.1 --set grid_points=100 --out " + dir.string());
  ASSERT_EQ(grid.code, 0) << grid.output;
  EXPECT_GT(expect_self_describing((dir / "fd.h5").string()), 4 * 6);
  EXPECT_GT(expect_self_describing((dir / "grid.h5").string()), 2 * 6);
  EXPECT_EQ(times_in_name_order((dir / "fd.h5").string(), "/profiles"),
            (std::vector<double>{0.5, 2, 10, 20}));
  // to_si is the factor the CSV's physical columns use: B_tilde * to_si = B_nT * 1e-9
  const H5Reader h5((dir / "fd.h5").string());
  const std::vector<double> B = h5.dataset("/profiles/t_0002/B_tilde");
  const double to_si = h5.attribute_double("/profiles/t_0002/B_tilde", "to_si");
  EXPECT_EQ(h5.attribute_string("/profiles/t_0002", "time_label"), "10");
  const adl::io::Table csv = adl::io::read_table_csv((dir / "fd_t10.csv").string());
  const std::vector<double> B_nT = adl::io::column(csv, "B_nT");
  ASSERT_EQ(B.size(), B_nT.size());
  for (size_t k = 0; k < B.size(); k += 17)
    EXPECT_NEAR(B[k] * to_si, B_nT[k] * 1e-9, 1e-6 * std::abs(B_nT[k] * 1e-9)) << k;
  fs::remove_all(dir);
}

TEST(FilesHdf5, SphParticlesAreSelfDescribingWithIntegerIdsAndFlags) {
  const fs::path dir = adl::testing::unique_temp_dir("files_hdf5_sph");
  const auto r = adlayer("sph --set sph_particles=200 --times 0.1,0.2,1 --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("snapshot"), std::string::npos) << "sph.h5 holds no snapshots: " << r.output;
  const std::string file = (dir / "sph.h5").string();
  EXPECT_GT(expect_self_describing(file), 3 * 2 * 10);
  EXPECT_EQ(times_in_name_order(file, "/particles"), (std::vector<double>{0.1, 0.2, 1}));
  const H5Reader h5(file);
  EXPECT_EQ(h5.attribute_string("/provenance", "kind"), "particles");
  // the ids in sph.h5 are those of the CSV, as integers
  const adl::io::Table csv = adl::io::read_table_csv((dir / "sph_ions_t1.csv").string());
  EXPECT_EQ(h5.dataset("/particles/t_0002/ions/id"), adl::io::column(csv, "id"));
  EXPECT_EQ(h5.dataset("/particles/t_0002/ions/flag"), adl::io::column(csv, "flag"));
  // sph.h5 is not a snapshot: --restart says what it is and what to give instead
  fs::create_directories(dir / "scene");
  std::ofstream(dir / "scene" / "s.lua") << "advance(0.1)\n";
  const auto restart = adlayer("run " + (dir / "scene" / "s.lua").string() + " --restart " + file +
                               " --out " + (dir / "scene").string());
  EXPECT_EQ(restart.code, 1) << restart.output;
  EXPECT_NE(restart.output.find("not an adlayer snapshot: it is the particles output of adlayer sph"),
            std::string::npos) << restart.output;
  EXPECT_NE(restart.output.find("snapshot()"), std::string::npos) << restart.output;
  fs::remove_all(dir);
}

TEST(FilesHdf5, SnapshotsAreSelfDescribingAndRestoreBitForBit) {
  const fs::path dir = adl::testing::unique_temp_dir("files_hdf5_snapshot");
  fs::create_directories(dir);
  std::ofstream(dir / "a.lua") << "set('sph_particles', 200)\nsolver('sph')\nadvance_to(0.1)\n"
                                  "snapshot('s.h5')\nadvance_to(0.2)\nwrite_profile('direct.csv')\n";
  std::ofstream(dir / "b.lua") << "restore('s.h5')\nadvance_to(0.2)\nwrite_profile('restarted.csv')\n";
  std::ofstream(dir / "c.lua") << "set('fd_points', 100)\nsolver('fd')\nadvance_to(0.1)\nsnapshot('fd.h5')\n"
                                  "set('grid_points', 50)\nsolver('grid')\nadvance_to(0.01)\nsnapshot('grid.h5')\n";
  for (const char* scene : {"a.lua", "b.lua", "c.lua"}) {
    const auto r = adlayer("run " + (dir / scene).string() + " --out " + dir.string());
    ASSERT_EQ(r.code, 0) << scene << ": " << r.output;
  }
  EXPECT_EQ(adl::testing::run_command("cmp " + (dir / "direct.csv").string() + " " +
                                      (dir / "restarted.csv").string()).code, 0);
  for (const char* f : {"s.h5", "fd.h5", "grid.h5"})
    EXPECT_GT(expect_self_describing((dir / f).string()), 1) << f;
  const H5Reader h5((dir / "s.h5").string());
  EXPECT_EQ(h5.attribute_string("/state/n_z", "si_unit"), "m");
  EXPECT_NEAR(h5.attribute_double("/state/n_z", "to_si"), 200 * 1.495978707e11, 1e3);  // [l] = 200 AU
  EXPECT_EQ(h5.attribute_string("/provenance", "kind"), "snapshot");
  fs::remove_all(dir);
}

// The seeds of fuzz/corpus_snapshot were written by the previous layout (layout 1: float64 ids
// and flags, one unit string for every array): they still read and continue.
TEST(FilesHdf5, SnapshotsOfThePreviousLayoutStillRestore) {
  for (const char* name : {"fd.h5", "grid.h5", "sph.h5"}) {
    const std::string path = std::string(ADL_SOURCE_DIR) + "/fuzz/corpus_snapshot/" + name;
    const H5Reader h5(path);
    ASSERT_FALSE(h5.has_attribute("/provenance", "layout_version")) << path << " is not layout 1";
    const adl::io::Snapshot s = adl::io::read_snapshot(path);
    EXPECT_FALSE(s.state.arrays.empty()) << name;
    const fs::path dir = adl::testing::unique_temp_dir(std::string("files_hdf5_old_") + name);
    fs::create_directories(dir);
    std::ofstream(dir / "r.lua") << "restore('" << path << "')\nadvance(0.01)\nwrite_profile('p.csv')\n";
    const auto r = adlayer("run " + (dir / "r.lua").string() + " --out " + dir.string());
    EXPECT_EQ(r.code, 0) << name << ": " << r.output;
    const adl::io::Table p = adl::io::read_table_csv((dir / "p.csv").string());
    EXPECT_TRUE(std::isfinite(adl::io::column(p, "B_tilde").at(0))) << name;
    fs::remove_all(dir);
  }
}
