// adlayer sweep: the summary CSV and the comparison figure of a local sweep (sweep_run.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "app/sweep/sweep_run.hpp"
#include "render/frame.hpp"
#include "render/text.hpp"
#include "render/output.hpp"
#include "solver/core/params.hpp"
#include "solver/io/atomic_file.hpp"

namespace adl::app::sweep {
namespace {

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The header and the last row of CASE/<command>_summary.csv; empty when there is none.
struct LastRow {
  std::vector<std::string> columns, values;
};
LastRow last_summary_row(const Plan& plan, const Case& c) {
  if (plan.command.empty()) return {};
  std::ifstream f(plan.out_dir + "/" + c.folder + "/" + plan.command[0] + "_summary.csv");
  std::string line, header, last;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header.empty()) header = line;
    else last = line;
  }
  if (header.empty() || last.empty()) return {};
  return {split_csv_line(header), split_csv_line(last)};
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// A name as drawn: as it is written (B_c, ion_c_prime), its '_' escaped from the
// renderer's subscript markup.
std::string drawn(const std::string& name) { return render::escape_markup(name); }

double number_or_nan(const std::string& s) {
  double v = 0;
  return parse_decimal(s, v) ? v : std::nan("");
}
}  // namespace

std::string write_summary(const Plan& plan, const std::vector<Outcome>& outcomes) {
  std::vector<LastRow> rows;
  std::vector<std::string> columns;  // of the first case with a summary
  for (const Case& c : plan.cases) {
    rows.push_back(last_summary_row(plan, c));
    if (columns.empty()) columns = rows.back().columns;
  }
  std::ostringstream s;
  s << "case,folder";
  for (const Axis& a : plan.axes) s << "," << csv_field(a.name);
  s << ",exit_status,process_wall_s,start_s";
  for (const auto& col : columns) s << "," << csv_field(col);
  s << "\n";
  for (size_t i = 0; i < plan.cases.size(); ++i) {
    const Case& c = plan.cases[i];
    s << c.index << "," << csv_field(c.folder);
    for (const auto& nv : c.values) s << "," << csv_field(nv.second);
    char times[64];
    std::snprintf(times, sizeof times, "%.6f,%.6f", outcomes[i].wall_s, outcomes[i].start_s);
    s << "," << outcomes[i].exit_status << "," << times;
    for (const auto& col : columns) {
      std::string v;
      for (size_t k = 0; k < rows[i].columns.size() && k < rows[i].values.size(); ++k)
        if (rows[i].columns[k] == col) v = rows[i].values[k];
      s << "," << csv_field(v);
    }
    s << "\n";
  }
  const std::string path = plan.out_dir + "/sweep_summary.csv";
  io::write_file_atomically(path, s.str());
  return path;
}

std::string write_figure(const Plan& plan, const std::vector<Outcome>& outcomes,
                         const std::string& column) {
  const Axis& x_axis = plan.axes.front();
  for (const auto& v : x_axis.values)
    if (!std::isfinite(number_or_nan(v))) {
      std::printf("sweep: no figure: %s's values are not numbers\n", x_axis.name.c_str());
      return "";
    }
  std::map<std::string, render::Series> lines;  // by the other axes' values
  for (size_t i = 0; i < plan.cases.size(); ++i) {
    const Case& c = plan.cases[i];
    const LastRow row = last_summary_row(plan, c);
    double y = std::nan("");
    for (size_t k = 0; k < row.columns.size() && k < row.values.size(); ++k)
      if (row.columns[k] == column) y = number_or_nan(row.values[k]);
    if (outcomes[i].exit_status != 0 || !std::isfinite(y)) continue;
    std::string key;
    for (size_t k = 1; k < c.values.size(); ++k)
      key += (key.empty() ? "" : ", ") + drawn(c.values[k].first) + " = " + c.values[k].second;
    render::Series& s = lines[key];
    s.label = key.empty() ? drawn(column) : key;
    s.x.push_back(number_or_nan(c.values[0].second));
    s.y.push_back(y);
  }
  if (lines.empty()) {
    std::printf("sweep: no figure: no finished case wrote the column '%s' in %s_summary.csv\n",
                column.c_str(), plan.command[0].c_str());
    return "";
  }
  render::Panel panel;
  panel.title = drawn(column) + " at the last output time against " + drawn(x_axis.name) + " (" +
                std::to_string(plan.cases.size()) + " cases)";
  panel.x.title = drawn(x_axis.name);
  panel.y.title = drawn(column);
  size_t colour = 0;
  for (auto& [key, s] : lines) {
    std::vector<std::pair<double, double>> xy;  // ascending in x
    for (size_t k = 0; k < s.x.size(); ++k) xy.push_back({s.x[k], s.y[k]});
    std::sort(xy.begin(), xy.end());
    for (size_t k = 0; k < xy.size(); ++k) s.x[k] = xy[k].first, s.y[k] = xy[k].second;
    s.color = render::palette::cycle(colour++);
    render::Series points = s;
    points.label.clear();
    points.style = render::SeriesStyle::Points;
    points.width = 4.0f;
    panel.series.push_back(s);
    panel.series.push_back(points);
  }
  render::FrameData frame;
  frame.panels = {panel};
  render::Renderer renderer(1280, 720);
  const std::string path = plan.out_dir + "/sweep.png";
  render::write_png(path, renderer.render(frame, render::Layout::PaperFig3));
  return path;
}

}  // namespace adl::app::sweep
