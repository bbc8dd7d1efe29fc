#pragma once
// The results of `adlayer bench` (cmd_bench.cpp): a row per solver, method and N, written as
// markdown tables, bench.csv and the figure of the error against the wall time.
#include <cmath>
#include <string>
#include <vector>

namespace adl::app::bench {

struct Row {
  std::string solver, method;
  long n = 0;
  int runs = 0;
  long steps = 0;           // measured (or predicted, when extrapolated)
  double stages = 0;        // RKL2 drift stages (sph rkl2)
  double wall = NAN;        // median, construction + advance (or extrapolated)
  double setup = NAN;       // median construction (the SPH's relaxation included)
  double per_step = NAN;    // advance / (steps N)
  double error = NAN;
  bool extrapolated = false, is_reference = false;
  std::string outcome;
  std::string note;
};

// A table's title, how to reproduce it, what its error is measured against, its head.
std::string table_header(const std::string& title, const std::string& reference,
                         const std::string& command_line);
std::string table_row(const Row& r);
void write_csv(const std::string& path, const std::vector<Row>& rows);

struct FigureOptions {
  std::string path;
  int width, height;
  double t;     // t~ of the runs
  int repeats;  // --repeats
  double z_max; // the error's window |z~| <= z_max
};
// Error against wall time, log-log: a line and points per solver/method, the 1 % target
// and the paper's wall time.
void write_figure(const FigureOptions& figure, const std::vector<Row>& rows);

}  // namespace adl::app::bench
