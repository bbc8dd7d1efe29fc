#pragma once
// The harness of the window's tests (test_view*.cpp): a private Xvfb, child processes with
// their output in a file, xdotool, and screenshots read back as pixels (ffmpeg's x11grab and
// its PNG decoder, to binary PPM). A suite is skipped, with the reason, without Xvfb or
// xdotool, or when adlayer has no SDL2.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/run_binary.hpp"

namespace adl::view_testing {

namespace fs = std::filesystem;

inline std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool have_program(const std::string& name) {
  return std::system(("command -v " + name + " > /dev/null 2>&1").c_str()) == 0;
}

inline std::string command_output(const std::string& cmd) { return adl::testing::run_command(cmd).output; }

// A child process running `command` with sh, output to a file, stdin from /dev/null;
// `display` empty: DISPLAY unset.
class Process {
 public:
  Process(const std::string& command, const fs::path& output, const std::string& display) {
    pid_ = fork();
    if (pid_ == 0) {
      if (display.empty()) unsetenv("DISPLAY");
      else setenv("DISPLAY", display.c_str(), 1);
      unsetenv("WAYLAND_DISPLAY");
      const std::string line = "exec " + command + " > '" + output.string() + "' 2>&1 < /dev/null";
      execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  ~Process() {
    if (pid_ > 0 && !exited_) {  // asked first, so that Xvfb removes its lock file
      terminate();
      if (wait(3) < 0) {
        kill(pid_, SIGKILL);
        waitpid(pid_, nullptr, 0);
      }
    }
  }
  void terminate() { kill(pid_, SIGTERM); }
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

// Waits until the file's text matches `pattern` (at or after `from`); the match, empty on
// time-out.
inline std::smatch wait_for(const fs::path& file, const std::string& pattern, std::string& text,
                            double seconds = 20, size_t from = 0) {
  const std::regex re(pattern);
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  std::smatch m;
  while (std::chrono::steady_clock::now() < end) {
    text = read_file(file);
    if (from > text.size()) from = text.size();
    text = text.substr(from);
    if (std::regex_search(text, m, re)) return m;
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  return std::smatch();
}

// RGB pixels (8 bits each), row by row.
struct Pixels {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  const uint8_t* at(int x, int y) const { return &rgb[(size_t(y) * width + x) * 3]; }
};

// A binary PPM (P6, maxval 255) as ffmpeg writes it.
inline Pixels read_ppm(const fs::path& path) {
  Pixels p;
  std::ifstream in(path, std::ios::binary);
  std::string magic;
  int maxval = 0;
  in >> magic >> p.width >> p.height >> maxval;
  in.get();
  if (magic != "P6" || maxval != 255 || p.width <= 0 || p.height <= 0) return Pixels{};
  p.rgb.resize(size_t(p.width) * p.height * 3);
  in.read(reinterpret_cast<char*>(p.rgb.data()), std::streamsize(p.rgb.size()));
  return in ? p : Pixels{};
}

// Any picture ffmpeg reads (a PNG), as pixels.
inline Pixels decode_picture(const fs::path& picture, const fs::path& ppm) {
  const std::string cmd = "ffmpeg -loglevel error -y -i '" + picture.string() +
                          "' -frames:v 1 -f image2 -vcodec ppm '" + ppm.string() + "'";
  if (std::system(cmd.c_str()) != 0) return Pixels{};
  return read_ppm(ppm);
}

struct WindowGeometry {
  int x = -1, y = -1, width = 0, height = 0;
};

class ViewTest : public ::testing::Test {
 protected:
  // screen: the Xvfb screen, WxH (a 1280x800 projector unless a suite asks otherwise).
  static void start_xvfb(const std::string& screen = "1280x800") {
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
    xvfb_ = new Process("Xvfb " + display_ + " -screen 0 " + screen + "x24 -nolisten tcp",
                        fs::temp_directory_path() / ("adlayer_test_view_xvfb" + display_.substr(1) + ".log"),
                        display_);
    for (int i = 0; i < 100; ++i) {  // until the server answers
      if (std::system(("DISPLAY=" + display_ + " xdotool getdisplaygeometry > /dev/null 2>&1").c_str()) == 0)
        return;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    skip_reason_ = "Xvfb did not start on " + display_;
  }
  static void SetUpTestSuite() { start_xvfb(); }
  static void TearDownTestSuite() {
    delete xvfb_;
    xvfb_ = nullptr;
  }
  void SetUp() override {
    if (!skip_reason_.empty()) GTEST_SKIP() << skip_reason_;
    dir_ = fs::temp_directory_path() / ("adlayer_test_view_" + adl::testing::test_tag());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string view_command(const std::string& options, const std::string& scene = "scenes/fig2.lua") const {
    const std::string path = scene[0] == '/' ? scene : std::string(ADL_SOURCE_DIR) + "/" + scene;
    return std::string(ADL_BINARY) + " view " + path + " --out '" + dir_.string() + "' --speed 20 " + options;
  }
  void xdotool(const std::string& args) const {
    ASSERT_EQ(std::system(("DISPLAY=" + display_ + " xdotool " + args).c_str()), 0) << args;
  }
  std::string window_id() const {
    std::string w = command_output("DISPLAY=" + display_ + " xdotool search --name 'adlayer view'");
    return w.substr(0, w.find('\n'));
  }
  WindowGeometry window_geometry() const {
    const std::string out =
        command_output("DISPLAY=" + display_ + " xdotool getwindowgeometry --shell " + window_id());
    WindowGeometry g;
    std::smatch m;
    const std::regex x("X=(-?\\d+)"), y("Y=(-?\\d+)"), w("WIDTH=(\\d+)"), h("HEIGHT=(\\d+)");
    if (std::regex_search(out, m, x)) g.x = std::stoi(m[1]);
    if (std::regex_search(out, m, y)) g.y = std::stoi(m[1]);
    if (std::regex_search(out, m, w)) g.width = std::stoi(m[1]);
    if (std::regex_search(out, m, h)) g.height = std::stoi(m[1]);
    return g;
  }
  // The whole screen now (ffmpeg's x11grab), as pixels.
  Pixels screenshot(const std::string& name) const {
    const fs::path ppm = dir_ / (name + ".ppm");
    const std::string cmd = "ffmpeg -loglevel error -y -f x11grab -draw_mouse 0 -i " + display_ +
                            " -frames:v 1 -f image2 -vcodec ppm '" + ppm.string() + "'";
    if (std::system(cmd.c_str()) != 0) return Pixels{};
    return read_ppm(ppm);
  }
  // Escape with the pointer over the window (no window manager: the focus follows it).
  void close_window() const { xdotool("mousemove 200 200 sleep 0.1 key Escape"); }
  // A key with the pointer over the window.
  void key(const std::string& keys) const { xdotool("mousemove 200 300 sleep 0.1 key --delay 30 " + keys); }

  static inline std::string skip_reason_, display_;
  static inline Process* xvfb_ = nullptr;
  fs::path dir_;
};

}  // namespace adl::view_testing
