// adlayer view under Xvfb, driven by xdotool: a slider drag changes a parameter through
// the logged set() path, the frame then differs from an untouched run, the window closes
// cleanly on Escape, and the frame shown is byte for byte the headless frame.
// Skipped (with the reason) without Xvfb or xdotool, or when adlayer has no SDL2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include "tests/run_binary.hpp"

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool have_program(const std::string& name) {
  return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0;
}

std::string command_output(const std::string& cmd) { return adl::testing::run_command(cmd).output; }

// A child process running `command` with sh, output to a file, stdin from /dev/null.
class Process {
 public:
  Process(const std::string& command, const fs::path& output, const std::string& display) {
    pid_ = fork();
    if (pid_ == 0) {
      setenv("DISPLAY", display.c_str(), 1);
      const std::string line = "exec " + command + " > '" + output.string() + "' 2>&1 < /dev/null";
      execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~Process() {
    if (pid_ > 0 && !exited_) {  // asked first, so that Xvfb removes its lock file
      kill(pid_, SIGTERM);
      if (wait(3) < 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
      }
    }
  }
  // The exit status, or -1 when it is still running after `seconds`.
  int wait(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return -1;
  }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
};

// Waits until the file's text matches `pattern`; returns the match (empty on time-out).
std::smatch wait_for(const fs::path& file, const std::string& pattern, std::string& text,
                     double seconds = 20) {
  const std::regex re(pattern);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::smatch m;
  while (std::chrono::steady_clock::now() < end) {
    text = read_file(file);
    if (std::regex_search(text, m, re)) return m;
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  return std::smatch();
}

class ViewTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!have_program("Xvfb") || !have_program("xdotool")) {
      skip_reason_ = "Xvfb or xdotool is not installed (apt-get install xvfb xdotool)";
      return;
    }
    const std::string probe = command_output(std::string(ADL_BINARY) + " view --no-such-option");
    if (probe.find("built without SDL2") != std::string::npos) {
      skip_reason_ = "adlayer was built without SDL2 (libsdl2-dev)";
      return;
    }
    display_ = ":" + std::to_string(90 + getpid() % 500);
    xvfb_ = new Process("Xvfb " + display_ + " -screen 0 1920x1080x24 -nolisten tcp",
                        fs::temp_directory_path() / "adlayer_test_view_xvfb.log", display_);
    for (int i = 0; i < 100; ++i) {  // until the server answers
      if (std::system(("DISPLAY=" + display_ + " xdotool getdisplaygeometry > /dev/null 2>&1").c_str()) == 0)
        return;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    skip_reason_ = "Xvfb did not start on " + display_;
  }
  static void TearDownTestSuite() {
    delete xvfb_;
    xvfb_ = nullptr;
  }
  void SetUp() override {
    if (!skip_reason_.empty()) GTEST_SKIP() << skip_reason_;
    dir_ = fs::temp_directory_path() /
           ("adlayer_test_view_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string view_command(const std::string& options) const {
    return std::string(ADL_BINARY) + " view " + ADL_SOURCE_DIR + "/scenes/fig2.lua --out '" +
           dir_.string() + "' --speed 20 " + options;
  }
  void xdotool(const std::string& args) const {
    ASSERT_EQ(std::system(("DISPLAY=" + display_ + " xdotool " + args).c_str()), 0) << args;
  }
  // Escape with the pointer over the window (no window manager: the focus follows it).
  void close_window() const { xdotool("mousemove 200 200 sleep 0.1 key Escape"); }

  static inline std::string skip_reason_, display_;
  static inline Process* xvfb_ = nullptr;
  fs::path dir_;
};

TEST_F(ViewTest, ShownFrameIsTheHeadlessFrame) {
  const fs::path out = dir_ / "out.txt";
  Process view(view_command("--hold-at 0.5 --dump-frame '" + (dir_ / "window.png").string() +
                            "' --dump-headless '" + (dir_ / "headless.png").string() + "'"),
               out, display_);
  std::string text;
  ASSERT_FALSE(wait_for(out, "held at t~ = 0.5\n", text).empty()) << text;
  close_window();
  ASSERT_EQ(view.wait(15), 0) << read_file(out);
  const std::string window = read_file(dir_ / "window.png"), headless = read_file(dir_ / "headless.png");
  ASSERT_GT(window.size(), 10000u);  // a real picture, not an empty one
  EXPECT_TRUE(window == headless) << "the window shows other pixels than the headless renderer";
}

TEST_F(ViewTest, SliderDragChangesParameterLogsItAndChangesTheFrame) {
  // Untouched: paused at t~ = 1.
  const fs::path plain_out = dir_ / "plain.txt";
  {
    Process view(view_command("--hold-at 1 --dump-frame '" + (dir_ / "plain.png").string() + "'"),
                 plain_out, display_);
    std::string text;
    ASSERT_FALSE(wait_for(plain_out, "held at t~ = 1\n", text).empty()) << text;
    close_window();
    ASSERT_EQ(view.wait(15), 0) << read_file(plain_out);
  }
  // Started paused; ion_c_prime (acts mid-run in fd) dragged to the right, then played.
  const fs::path out = dir_ / "dragged.txt";
  Process view(view_command("--paused --print-controls --hold-at 1 --dump-frame '" +
                            (dir_ / "dragged.png").string() + "'"),
               out, display_);
  std::string text;
  const std::smatch c =
      wait_for(out, "control ion_c_prime (\\d+) (\\d+) (\\d+) (\\d+)\n", text);
  ASSERT_FALSE(c.empty()) << text;
  const int x0 = std::stoi(c[1]), y0 = std::stoi(c[2]), x1 = std::stoi(c[3]), y1 = std::stoi(c[4]);
  const int y = (y0 + y1) / 2;
  // Window coordinates: moves relative to the window.
  std::string window = command_output("DISPLAY=" + display_ + " xdotool search --name 'adlayer view'");
  window = window.substr(0, window.find('\n'));
  ASSERT_FALSE(window.empty());
  const std::string move = "mousemove --window " + window + " ";
  xdotool(move + std::to_string(x0 + 3) + " " + std::to_string(y) + " sleep 0.1 mousedown 1");
  for (int i = 1; i <= 5; ++i)  // to 70 % of the slider, in steps
    xdotool(move + std::to_string(x0 + 3 + i * (x1 - x0) * 7 / 50) + " " + std::to_string(y) +
            " sleep 0.05");
  xdotool("mouseup 1");
  const std::smatch set =
      wait_for(out, "log: t~ = ([0-9.e+-]+): set ion_c_prime = ([0-9.e+-]+) ", text);
  ASSERT_FALSE(set.empty()) << text;
  EXPECT_DOUBLE_EQ(std::stod(set[1]), 0.02);  // paused at the first step of t~ = 0.02
  const double value = std::stod(set[2]);
  EXPECT_GT(value, 4e-44);  // dragged to the right of the default
  EXPECT_LE(value, 1e-30);  // within the table's range
  xdotool("key space");  // play
  ASSERT_FALSE(wait_for(out, "held at t~ = 1\n", text).empty()) << text;
  close_window();
  ASSERT_EQ(view.wait(15), 0) << read_file(out);
  EXPECT_NE(read_file(out).find("view: closed after"), std::string::npos);
  const std::string plain = read_file(dir_ / "plain.png"), dragged = read_file(dir_ / "dragged.png");
  ASSERT_GT(plain.size(), 10000u);
  ASSERT_GT(dragged.size(), 10000u);
  EXPECT_FALSE(plain == dragged) << "the slider change did not change the frame";
}

TEST_F(ViewTest, RefusesBadOptions) {
  const std::string out = command_output(std::string(ADL_BINARY) + " view --speed -1");
  EXPECT_NE(out.find("--speed and --step must be positive"), std::string::npos) << out;
  const std::string set = command_output(std::string(ADL_BINARY) + " view --set alpha0=-1");
  EXPECT_NE(set.find("--set: "), std::string::npos) << set;
  EXPECT_NE(set.find("alpha0"), std::string::npos) << set;
}

}  // namespace
