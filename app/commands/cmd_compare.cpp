// adlayer compare: error norms of one profile CSV against another (the reference), per field.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <memory>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "solver/io/csv.hpp"
#include "solver/core/norms.hpp"

namespace {
using namespace adl;

bool has_column(const io::Table& t, const std::string& name) {
  return std::find(t.columns.begin(), t.columns.end(), name) != t.columns.end();
}

struct CompareArgs {
  std::vector<std::string> files, fields;
  double z_max = std::numeric_limits<double>::infinity(), tol = -1.0;
  std::string norm = "L1";
};

int run_compare(const CompareArgs& a) {
  const std::vector<std::string>& files = a.files;
  std::vector<std::string> fields = a.fields;
  const double z_max = a.z_max, tol = a.tol;
  const std::string& norm = a.norm;
  if (files.size() != 2)
    throw app::UsageError("give exactly two CSV files (the second is the reference), got " +
                          std::to_string(files.size()));
  const io::Table sample = io::read_table_csv(files[0]);
  const io::Table reference = io::read_table_csv(files[1]);
  for (const auto* t : {&sample, &reference})
    if (!has_column(*t, "z_tilde"))
      throw app::UsageError("'" + files[t == &sample ? 0 : 1] + "' has no z_tilde column");
  if (fields.empty()) {
    for (const char* f : {"rho_tilde", "B_tilde", "vd_tilde", "v_tilde"})
      if (has_column(sample, f) && has_column(reference, f)) fields.push_back(f);
    if (fields.empty()) throw app::UsageError("the files share none of rho_tilde, B_tilde, vd_tilde, v_tilde");
  }
  const std::vector<double> z = io::column(sample, "z_tilde");
  // The reference must ascend in z for interpolation.
  const std::vector<double> z_ref_raw = io::column(reference, "z_tilde");
  std::vector<size_t> order(z_ref_raw.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return z_ref_raw[a] < z_ref_raw[b]; });
  std::vector<double> z_ref(order.size());
  for (size_t k = 0; k < order.size(); ++k) z_ref[k] = z_ref_raw[order[k]];

  std::printf("compare %s against %s (|z~| <= %g)\n", files[0].c_str(), files[1].c_str(), z_max);
  std::printf("%-12s %7s %12s %12s %12s %12s %12s\n", "field", "N", "L1", "L2", "Linf", "L1_rel",
              "L2_rel");
  bool above = false;
  for (const auto& field : fields) {
    const std::vector<double> f = io::column(sample, field);
    const std::vector<double> f_ref_raw = io::column(reference, field);
    std::vector<double> f_ref(order.size());
    for (size_t k = 0; k < order.size(); ++k) f_ref[k] = f_ref_raw[order[k]];
    const ErrorNorms e = error_norms(z, f, z_ref, f_ref, NormWindow{z_max, field_parity(field)});
    const bool fail = tol >= 0.0 && !(norm_value(e, norm) <= tol);
    above = above || fail;
    std::printf("%-12s %7zu %12.4e %12.4e %12.4e %12.4e %12.4e%s\n", field.c_str(), e.count, e.L1,
                e.L2, e.Linf, e.L1_rel, e.L2_rel, fail ? "  ABOVE TOL" : "");
  }
  if (tol >= 0.0)
    std::printf("%s: %s %s --tol %g\n", above ? "FAIL" : "ok", norm.c_str(),
                above ? "above" : "within", tol);
  return above ? 1 : 0;
}

app::Runner define_compare(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  app.add_option("files", a->files, "the profile CSV, then the reference CSV (columns z_tilde "
                 "and the fields)")->type_name("A.csv B.csv");
  app.add_option("--fields", a->fields, "columns to compare (default: those of rho_tilde, "
                 "B_tilde, vd_tilde, v_tilde in both files)")->type_name("F1,F2,...")
      ->delimiter(',')->allow_extra_args(false);
  app.add_option("--zmax", a->z_max, "compare only |z~| <= Z (z~: Shu's length unit; default "
                 "all)")->type_name("Z")->check(app::number_in(0, 1e300));
  app.add_option("--tol", a->tol, "exit 1 when the --norm of a field exceeds T (default: no "
                 "check)")->type_name("T")->check(app::number_in(0, 1e300));
  app.add_option("--norm", a->norm, "the norm --tol checks")->check(app::one_of(norm_names()))
      ->capture_default_str();
  return [a](const std::string&) { return run_compare(*a); };
}
}  // namespace

ADL_COMMAND("compare", "A.csv B.csv [--fields F1,F2,...] [--zmax Z] [--tol T] [--norm L1|L2|Linf|L1_rel|L2_rel]",
            "error norms of profile A against reference B per field; exit 1 if a norm exceeds --tol",
            "  adlayer compare out/fd/fd_t1.csv out/grid/grid_t1.csv --zmax 3\n"
            "  adlayer compare a.csv ref.csv --fields B_tilde --norm L1_rel --tol 2.5e-3\n",
            define_compare);
