// adlayer view under Xvfb, driven by xdotool: a slider drag changes a parameter through
// the logged set() path, the frame then differs from an untouched run, the window closes
// cleanly on Escape, and the frame shown is byte for byte the headless frame.
// Skipped (with the reason) without Xvfb or xdotool, or when adlayer has no SDL2.
#include "tests/app/test_view_harness.hpp"
#include "tests/run_binary.hpp"

namespace {
using namespace adl::view_testing;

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
  const std::string window = window_id();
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
