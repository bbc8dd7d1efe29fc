// adlayer compare: error norms of one profile CSV against another (the reference), per field.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <sstream>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "solver/io/csv.hpp"
#include "solver/core/norms.hpp"

namespace {
using namespace adl;

double parse_number(const std::string& option, const std::string& text, double min) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v) ||
      v < min)
    throw app::UsageError(option + ": '" + text + "' is not a number >= " + std::to_string(min));
  return v;
}

bool has_column(const io::Table& t, const std::string& name) {
  return std::find(t.columns.begin(), t.columns.end(), name) != t.columns.end();
}

int run_compare(const std::vector<std::string>& args, const std::string&) {
  std::vector<std::string> files, fields;
  double z_max = std::numeric_limits<double>::infinity(), tol = -1.0;
  std::string norm = "L1";
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&] { return app::option_value(args, i); };
    if (a == "--fields") {
      std::stringstream ss(value());
      std::string item;
      while (std::getline(ss, item, ','))
        if (!item.empty()) fields.push_back(item);
      if (fields.empty()) throw app::UsageError("--fields: give column names, e.g. rho_tilde,B_tilde");
    } else if (a == "--zmax") {
      z_max = parse_number(a, value(), 0.0);
    } else if (a == "--tol") {
      tol = parse_number(a, value(), 0.0);
    } else if (a == "--norm") {
      norm = value();
      if (std::find(norm_names().begin(), norm_names().end(), norm) == norm_names().end()) {
        std::string allowed;
        for (const auto& k : norm_names()) allowed += (allowed.empty() ? "" : ", ") + k;
        throw app::UsageError("--norm: '" + norm + "' is not a norm; allowed: " + allowed);
      }
    } else if (!a.empty() && a[0] == '-') {
      throw app::UsageError("unknown option '" + a + "'");
    } else {
      files.push_back(a);
    }
  }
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
}  // namespace

ADL_COMMAND("compare", "A.csv B.csv [--fields F1,F2,...] [--zmax Z] [--tol T] [--norm L1|L2|Linf|L1_rel|L2_rel]",
            "error norms of profile A against reference B per field; exit 1 if a norm exceeds --tol",
            run_compare);
