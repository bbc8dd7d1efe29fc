#include "app/sweep/sweep_plan.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/cli.hpp"
#include "solver/io/atomic_file.hpp"

namespace adl::app::sweep {

Axis parse_axis(const std::string& spec) {
  const size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw UsageError("--set: '" + spec + "' is not NAME=V1,V2,...; e.g. alpha0=0.25,1,4");
  Axis a{spec.substr(0, eq), {}};
  std::stringstream ss(spec.substr(eq + 1));
  std::string v;
  while (std::getline(ss, v, ',')) {
    if (v.empty()) throw UsageError("--set: '" + spec + "' has an empty value");
    if (std::find(a.values.begin(), a.values.end(), v) != a.values.end())
      throw UsageError("--set: '" + spec + "' gives " + v + " twice");
    Params scratch;
    apply_sets({a.name + "=" + v}, scratch);  // the table's checks and messages
    a.values.push_back(v);
  }
  if (a.values.empty()) throw UsageError("--set: '" + spec + "' has no values");
  return a;
}

std::string folder_name(size_t index, size_t count,
                        const std::vector<std::pair<std::string, std::string>>& values) {
  const int width = int(std::to_string(count > 0 ? count - 1 : 0).size());
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*zu", width, index);
  std::string name = buf;
  for (const auto& [n, v] : values) name += "_" + n + "=" + v;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '+' && c != '-' &&
        c != '=' && c != '_')
      c = '_';
  return name;
}

namespace {
bool sets_name(const std::vector<std::string>& command, const std::string& name) {
  for (size_t i = 0; i + 1 < command.size(); ++i)
    if (command[i] == "--set" && command[i + 1].rfind(name + "=", 0) == 0) return true;
  return false;
}
}  // namespace

Plan make_plan(std::vector<Axis> axes, std::vector<std::string> command, const std::string& out_dir,
               const std::string& program) {
  if (axes.empty()) throw UsageError("--set NAME=V1,V2,... is required (the swept parameters)");
  if (command.empty())
    throw UsageError("give the command to sweep after '--', e.g. -- fd --times 1,2");
  for (const auto& w : command)
    if (w == "--out" || w.rfind("--out=", 0) == 0)
      throw UsageError("the swept command must not set --out: each case writes to its folder "
                       "under the sweep's --out");
  for (const Axis& a : axes)
    if (sets_name(command, a.name))
      throw UsageError("--set: " + a.name + " is swept and also set in the command after '--'");
  Plan p{std::move(axes), program, std::move(command), std::filesystem::absolute(out_dir).string(), {}};
  size_t total = 1;
  for (const Axis& a : p.axes) total *= a.values.size();
  if (total > 100000) throw UsageError("--set: the sweep has " + std::to_string(total) +
                                       " cases; at most 100000 are allowed");
  for (size_t i = 0; i < total; ++i) {
    Case c;
    c.index = i;
    size_t rest = i;
    for (size_t k = p.axes.size(); k-- > 0;) {
      const Axis& a = p.axes[k];
      c.values.insert(c.values.begin(), {a.name, a.values[rest % a.values.size()]});
      rest /= a.values.size();
    }
    c.folder = folder_name(i, total, c.values);
    c.argv = {p.program};
    c.argv.insert(c.argv.end(), p.command.begin(), p.command.end());
    for (const auto& [n, v] : c.values) c.argv.insert(c.argv.end(), {"--set", n + "=" + v});
    c.argv.insert(c.argv.end(), {"--out", p.out_dir + "/" + c.folder});
    p.cases.push_back(std::move(c));
  }
  return p;
}

std::string shell_line(const std::vector<std::string>& argv) {
  std::string line;
  for (const auto& w : argv) {
    const bool plain = !w.empty() && std::all_of(w.begin(), w.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || std::string("._-+=/,:").find(c) != std::string::npos;
    });
    std::string q = "'";
    for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    line += (line.empty() ? "" : " ") + (plain ? w : q + "'");
  }
  return line;
}

namespace {
std::string case_lines(const Plan& plan) {
  std::string text;
  for (const Case& c : plan.cases) text += shell_line(c.argv) + "\n";
  return text;
}
}  // namespace

std::string emit_slurm(const Plan& plan, const std::string& time_limit) {
  const std::string cases = plan.out_dir + "/sweep_cases.txt";
  const std::string script = plan.out_dir + "/sweep.slurm";
  io::write_file_atomically(cases, case_lines(plan));
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# adlayer sweep: " << plan.cases.size() << " cases, one per array task; task i runs line "
    << "i+1 of sweep_cases.txt.\n# Submit with: sbatch " << shell_line({script}) << "\n"
    << "#SBATCH --job-name=adlayer-sweep\n"
    << "#SBATCH --array=0-" << plan.cases.size() - 1 << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --time=" << time_limit << "\n"
    << "#SBATCH --output=" << plan.out_dir << "/slurm_%A_%a.out\n"
    << "set -euo pipefail\n"
    << "cases=" << shell_line({cases}) << "\n"
    << "line=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$cases\")\n"
    << "if [ -z \"$line\" ]; then echo \"no case $SLURM_ARRAY_TASK_ID in $cases\" >&2; exit 2; fi\n"
    << "echo \"adlayer sweep case $SLURM_ARRAY_TASK_ID: $line\"\n"
    << "eval \"$line\"\n";
  io::write_file_atomically(script, s.str());
  std::filesystem::permissions(script, std::filesystem::perms::owner_exec, std::filesystem::perm_options::add);
  return script;
}

std::string emit_parallel(const Plan& plan) {
  const std::string tasks = plan.out_dir + "/sweep_tasks.txt";
  io::write_file_atomically(tasks, case_lines(plan));
  return tasks;
}

}  // namespace adl::app::sweep
