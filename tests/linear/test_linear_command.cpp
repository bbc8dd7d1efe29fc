// adlayer linear (app/commands/cmd_linear.cpp): one run, its CSV, and bad input refused
// with exit 2 and a message naming the option.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/run_binary.hpp"

namespace {
using adl::testing::run_adlayer;

TEST(LinearCommand, RunsAndWritesCsv) {
  const auto dir = adl::testing::unique_temp_dir("linear");
  std::filesystem::create_directories(dir);
  const std::string csv = (dir / "s.csv").string();
  const auto r = run_adlayer("linear --set alpha0=0 --parity even --flux frozen --k 0.6:1.4:5 "
                             "--nz 40 --csv " + csv);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("marginal k z_inf = 0.99"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("lambda_AU"), std::string::npos) << r.output;
  std::ifstream f(csv);
  std::string line;
  int rows = 0;
  std::getline(f, line);
  EXPECT_EQ(line, "flux,parity,k_zinf,k_tilde,lambda_tilde,lambda_AU,s_tilde,s_per_Myr,omega_tilde");
  while (std::getline(f, line)) ++rows;
  EXPECT_EQ(rows, 5);
}

TEST(LinearCommand, BadInputRefused) {
  struct Case {
    std::string args, option;
  };
  for (const Case& c : {Case{"--k 0:1:5", "--k"}, Case{"--k 1:0.5:5", "--k"},
                        Case{"--k 0.1:1:2", "--k"}, Case{"--k abc", "--k"},
                        Case{"--parity sideways", "--parity"}, Case{"--flux leaky", "--flux"},
                        Case{"--nz 8", "--nz"}, Case{"--k-units m", "--k-units"},
                        Case{"--set alpha0=-1", "--set"}, Case{"--bogus 1", "--bogus"}}) {
    const auto r = run_adlayer("linear " + c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.option), std::string::npos) << c.args << "\n" << r.output;
  }
}

}  // namespace
