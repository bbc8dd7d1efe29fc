#pragma once
// Shared by the tests that run the adlayer binary (ADL_BINARY): run a command with its
// output captured, and make a fresh temporary folder unique to the running test.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace adl::testing {

struct CommandResult {
  int code;            // exit status (-1 if the command did not exit normally)
  std::string output;  // stdout and stderr together
};

// Runs `command` with sh, stderr joined to stdout.
inline CommandResult run_command(const std::string& command) {
  CommandResult r{-1, {}};
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The running test's name, usable in a file name (ctest runs tests in parallel processes).
inline std::string test_tag() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string tag = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : tag)
    if (c == '/') c = '_';
  return tag;
}

// adlayer ARGS, with stdin_text on standard input when given (else stdin is empty).
inline CommandResult run_adlayer(const std::string& args, const std::string& stdin_text = "") {
  const std::filesystem::path input =
      std::filesystem::temp_directory_path() / ("adlayer_stdin_" + test_tag());
  std::ofstream(input) << stdin_text;
  return run_command(std::string(ADL_BINARY) + " " + args + " < " + input.string());
}

// A fresh (removed) folder under the temporary directory, unique to this test.
inline std::filesystem::path unique_temp_dir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("adlayer_test_" + name + "_" + test_tag());
  std::filesystem::remove_all(d);
  return d;
}

// The frames ffprobe counts in a movie (-1 if it cannot read it).
inline long movie_frame_count(const std::filesystem::path& movie) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=nb_read_frames -of csv=p=0 '" + movie.string() + "'";
  FILE* p = popen(cmd.c_str(), "r");
  long n = -1;
  if (p && std::fscanf(p, "%ld", &n) != 1) n = -1;
  if (p) pclose(p);
  return n;
}

}  // namespace adl::testing
