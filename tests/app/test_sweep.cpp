// adlayer sweep (issue 16): a 2x2 fd sweep runs locally (folders, summary CSV, figure), a
// failing case shows its exit status, and the emitted Slurm script and GNU parallel list are
// checked (bash -n, the array range, one line per case; one emitted line is run).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/run_binary.hpp"

namespace fs = std::filesystem;

namespace {
using adl::testing::CommandResult;
using adl::testing::run_adlayer;
using adl::testing::run_command;

bool has(const std::string& s, const std::string& text) { return s.find(text) != std::string::npos; }

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream f(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(f, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}

size_t index_of(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}
}  // namespace

TEST(Sweep, TwoByTwoFdRunsLocallyWithFoldersSummaryAndFigure) {
  const fs::path out = adl::testing::unique_temp_dir("sweep_local");
  const CommandResult r = run_adlayer("sweep --set alpha0=0.5,2 --set fd_points=200,400 --jobs 2 --out " +
                                      out.string() + " -- fd --times 0.5,1");
  ASSERT_EQ(r.code, 0) << r.output;
  const char* folders[] = {"0_alpha0=0.5_fd_points=200", "1_alpha0=0.5_fd_points=400",
                           "2_alpha0=2_fd_points=200", "3_alpha0=2_fd_points=400"};
  for (const char* f : folders) {
    EXPECT_TRUE(fs::exists(out / f / "fd_summary.csv")) << f;
    EXPECT_TRUE(fs::exists(out / f / "fd_t1.csv")) << f;
    EXPECT_TRUE(has(lines_of(out / f / "log.txt").back(), "fd: wrote 2 profiles")) << f;
  }
  const std::vector<std::string> summary = lines_of(out / "sweep_summary.csv");
  ASSERT_EQ(summary.size(), 5u);
  const std::vector<std::string> header = fields(summary[0]);
  for (size_t i = 1; i < summary.size(); ++i) {
    const std::vector<std::string> row = fields(summary[i]);
    EXPECT_EQ(row[index_of(header, "exit_status")], "0") << summary[i];
    EXPECT_EQ(row[index_of(header, "folder")], folders[i - 1]);
    EXPECT_EQ(row[index_of(header, "t_tilde")], "1") << summary[i];  // the case's last row
    EXPECT_GT(std::stod(row[index_of(header, "B_c")]), 0.0) << summary[i];
  }
  // a stronger field (alpha0 = 2) keeps more of the central field at t~ = 1: the values differ
  EXPECT_NE(fields(summary[1])[index_of(header, "B_c")], fields(summary[3])[index_of(header, "B_c")]);
  ASSERT_TRUE(fs::exists(out / "sweep.png"));
  EXPECT_GT(fs::file_size(out / "sweep.png"), 5000u);
}

TEST(Sweep, RunsAtMostJobsCasesAtOnce) {
  const fs::path out = adl::testing::unique_temp_dir("sweep_jobs");
  const CommandResult r = run_adlayer("sweep --set alpha0=0.5,1,2,4,8 --jobs 2 --out " + out.string() +
                                      " -- fd --set fd_points=2000 --times 1");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<std::string> summary = lines_of(out / "sweep_summary.csv");
  ASSERT_EQ(summary.size(), 6u);
  const std::vector<std::string> header = fields(summary[0]);
  std::vector<double> start, end;
  for (size_t i = 1; i < summary.size(); ++i) {
    const std::vector<std::string> row = fields(summary[i]);
    start.push_back(std::stod(row[index_of(header, "start_s")]));
    end.push_back(start.back() + std::stod(row[index_of(header, "process_wall_s")]));
  }
  size_t most = 0;
  for (size_t i = 0; i < start.size(); ++i) {  // cases running when case i started
    size_t running = 0;
    for (size_t k = 0; k < start.size(); ++k) running += start[k] <= start[i] && end[k] > start[i];
    most = std::max(most, running);
  }
  EXPECT_EQ(most, 2u);  // two at once, never three
}

TEST(Sweep, AFailingCaseShowsItsStatusAndTheSweepExitsOne) {
  const fs::path out = adl::testing::unique_temp_dir("sweep_fail");
  // fd_dt_max = 1e-6 to t~ = 11 needs more than the step budget: that case exits 1 up front
  const CommandResult r = run_adlayer("sweep --set fd_dt_max=0.02,1e-6 --out " + out.string() +
                                      " -- fd --set fd_points=200 --times 11");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(has(r.output, "FAILED in ")) << r.output;
  EXPECT_TRUE(has(r.output, "exit status 1")) << r.output;
  EXPECT_TRUE(has(r.output, "1 of 2 cases failed")) << r.output;
  const std::vector<std::string> summary = lines_of(out / "sweep_summary.csv");
  ASSERT_EQ(summary.size(), 3u);
  const std::vector<std::string> header = fields(summary[0]);
  EXPECT_EQ(fields(summary[1])[index_of(header, "exit_status")], "0");
  EXPECT_EQ(fields(summary[2])[index_of(header, "exit_status")], "1");
  EXPECT_TRUE(has(lines_of(out / fields(summary[2])[1] / "log.txt").front(), "fd_dt_max"));
}

TEST(Sweep, EmitsASlurmJobArrayThatBashAccepts) {
  const fs::path out = adl::testing::unique_temp_dir("sweep_slurm");
  const CommandResult r = run_adlayer("sweep --set alpha0=0.25,1,4 --set ion_c_prime=0,4e-44 --emit slurm "
                                      "--slurm-time 02:00:00 --out " + out.string() + " -- sph --times 1");
  ASSERT_EQ(r.code, 0) << r.output;
  const fs::path script = out / "sweep.slurm";
  ASSERT_TRUE(fs::exists(script));
  EXPECT_EQ(run_command("bash -n " + script.string()).code, 0);
  const std::vector<std::string> s = lines_of(script);
  EXPECT_EQ(s.front(), "#!/bin/bash");
  std::string text;
  for (const auto& l : s) text += l + "\n";
  EXPECT_TRUE(has(text, "\n#SBATCH --array=0-5\n")) << text;
  EXPECT_TRUE(has(text, "\n#SBATCH --time=02:00:00\n")) << text;
  const std::vector<std::string> cases = lines_of(out / "sweep_cases.txt");
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_TRUE(has(cases[5], "sph --times 1 --set alpha0=4 --set ion_c_prime=4e-44 --out ")) << cases[5];
  EXPECT_FALSE(fs::exists(out / "sweep_summary.csv"));  // written, not run
  // the array task's line selection, as Slurm would run task 4 (without running the case)
  const CommandResult task = run_command("cd " + out.string() + " && SLURM_ARRAY_TASK_ID=4 bash -c "
                                         "'sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" sweep_cases.txt'");
  EXPECT_EQ(task.output, cases[4] + "\n");
}

TEST(Sweep, TheSlurmScriptRunsItsTaskOutsideSlurm) {
  const fs::path out = adl::testing::unique_temp_dir("sweep_slurm_task");
  ASSERT_EQ(run_adlayer("sweep --set alpha0=0.5,2 --emit slurm --out " + out.string() +
                        " -- fd --set fd_points=200 --times 0.5").code, 0);
  const fs::path script = out / "sweep.slurm";
  const CommandResult task = run_command("SLURM_ARRAY_TASK_ID=1 bash " + script.string());
  ASSERT_EQ(task.code, 0) << task.output;
  EXPECT_TRUE(fs::exists(out / "1_alpha0=2" / "fd_summary.csv"));
  EXPECT_FALSE(fs::exists(out / "0_alpha0=0.5"));  // only its own case
  const CommandResult past = run_command("SLURM_ARRAY_TASK_ID=2 bash " + script.string());
  EXPECT_EQ(past.code, 2) << past.output;
  EXPECT_TRUE(has(past.output, "no case 2")) << past.output;
}

TEST(Sweep, EmitsAGnuParallelListWithOneRunnableLinePerCase) {
  const fs::path out = adl::testing::unique_temp_dir("sweep parallel");  // a space: quoted lines
  const CommandResult r = run_adlayer("sweep --set alpha0=0.5,2 --set fd_points=200,300,400 --emit parallel "
                                      "--out '" + out.string() + "' -- fd --times 0.5");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<std::string> tasks = lines_of(out / "sweep_tasks.txt");
  ASSERT_EQ(tasks.size(), 6u);
  for (const auto& t : tasks) EXPECT_EQ(t.rfind(std::string(ADL_BINARY) + " fd --times 0.5 --set alpha0=", 0), 0u) << t;
  const CommandResult one = run_command(tasks[1]);  // a line runs as it stands
  ASSERT_EQ(one.code, 0) << one.output;
  EXPECT_TRUE(fs::exists(out / "1_alpha0=0.5_fd_points=300" / "fd_summary.csv"));
}

TEST(Sweep, AChoiceAxisRunsAndSaysWhyThereIsNoFigure) {
  const fs::path out = adl::testing::unique_temp_dir("sweep_choice");
  const CommandResult r = run_adlayer("sweep --set energy_equation=false,true --out " + out.string() +
                                      " -- fd --set fd_points=200 --times 0.5");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(has(r.output, "no figure: energy_equation's values are not numbers")) << r.output;
  EXPECT_FALSE(fs::exists(out / "sweep.png"));
  EXPECT_EQ(lines_of(out / "sweep_summary.csv").size(), 3u);
}

TEST(Sweep, RefusesBadInputWithExitTwo) {
  const fs::path out = adl::testing::unique_temp_dir("sweep_bad");
  const std::string o = " --out " + out.string();
  const CommandResult bad_value = run_adlayer("sweep --set alpha0=1,-1" + o + " -- fd --times 1");
  EXPECT_EQ(bad_value.code, 2) << bad_value.output;
  EXPECT_TRUE(has(bad_value.output, "--set: ")) << bad_value.output;
  EXPECT_TRUE(has(bad_value.output, "alpha0")) << bad_value.output;
  const CommandResult no_command = run_adlayer("sweep --set alpha0=1,2" + o);
  EXPECT_EQ(no_command.code, 2);
  EXPECT_TRUE(has(no_command.output, "after '--'")) << no_command.output;
  const CommandResult own_out = run_adlayer("sweep --set alpha0=1,2" + o + " -- fd --times 1 --out x");
  EXPECT_EQ(own_out.code, 2);
  EXPECT_TRUE(has(own_out.output, "must not set --out")) << own_out.output;
  const CommandResult twice = run_adlayer("sweep --set alpha0=1,2" + o + " -- fd --times 1 --set alpha0=3");
  EXPECT_EQ(twice.code, 2);
  EXPECT_TRUE(has(twice.output, "alpha0 is swept")) << twice.output;
  const CommandResult emit = run_adlayer("sweep --set alpha0=1,2 --emit pbs" + o + " -- fd --times 1");
  EXPECT_EQ(emit.code, 2);
  EXPECT_TRUE(has(emit.output, "--emit")) << emit.output;
}
