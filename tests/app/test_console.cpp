// The console as a REPL: continuation lines, values printed with their contents, Ctrl-C
// interrupting a running advance with the state kept (in a real terminal: tmux), history
// kept between sessions, scenes found by name.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "tests/run_binary.hpp"

using namespace adl::testing;

TEST(Console, ContinuesAnUnfinishedChunkOnTheNextLine) {
  const auto r = run_adlayer("console", "for i = 1, 3 do\n  print(i * 10)\nend\nprint('done')\n");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("10\n20\n30\ndone"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("error"), std::string::npos) << r.output;
}

TEST(Console, PrintsTablesWithTheirContentsAndCountsAsIntegers) {
  const auto r = run_adlayer(
      "console", "t = {steps = 34.0, flux = 0.5, name = 'sph', list = {1, 2.5}}\nt\n6 / 2\n7 / 2\n");
  EXPECT_NE(r.output.find("{flux = 0.5, list = {1, 2.5}, name = \"sph\", steps = 34}"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("\n3\n3.5\n"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("table: 0x"), std::string::npos) << r.output;
}

TEST(Console, FindsAShippedSceneByNameFromAnyFolder) {
  const auto dir = unique_temp_dir("scene_by_name");
  std::filesystem::create_directories(dir);
  const auto r = run_command("cd " + dir.string() + " && " + ADL_BINARY + " run fig1 --out .");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "fig1.png")) << r.output;
  const auto missing = run_command(std::string(ADL_BINARY) + " run no_such_scene");
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("in scenes/"), std::string::npos) << missing.output;
}

namespace {
// A console in a detached tmux session of its own (a real terminal for readline).
class TmuxConsole {
 public:
  TmuxConsole(const std::string& name, const std::string& history) : name_("adl_" + name) {
    run_command("tmux kill-session -t " + name_);
    run_command("tmux new-session -d -x 160 -y 50 -s " + name_ + " 'ADLAYER_HISTORY=" + history +
                " " + ADL_BINARY + " console'");
  }
  ~TmuxConsole() { run_command("tmux kill-session -t " + name_); }
  void type(const std::string& text) {
    run_command("tmux send-keys -t " + name_ + " -l '" + text + "'");
    run_command("tmux send-keys -t " + name_ + " Enter");
  }
  void ctrl_c() { run_command("tmux send-keys -t " + name_ + " C-c"); }
  std::string screen() { return run_command("tmux capture-pane -p -S -100 -t " + name_).output; }
  // Waits until the screen holds `text` `count` times (or the time is up); tmux drops the
  // screen lines' trailing blanks.
  bool wait_for(const std::string& text, int count = 1, double seconds = 60) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      const std::string s = screen();
      int found = 0;
      for (size_t at = s.find(text); at != std::string::npos; at = s.find(text, at + 1)) ++found;
      if (found >= count) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return false;
  }

 private:
  std::string name_;
};
}  // namespace

TEST(Console, CtrlCInterruptsARunningAdvanceAndKeepsTheState) {
  if (run_command("command -v tmux").code != 0) GTEST_SKIP() << "tmux is not installed";
  const auto dir = unique_temp_dir("console_interrupt");
  std::filesystem::create_directories(dir);
  const std::string history = (dir / "history").string();
  {
    TmuxConsole console(test_tag(), history);
    ASSERT_TRUE(console.wait_for("adlayer>")) << console.screen();
    console.type("set(\"sph_particles\", 4000); solver(\"sph\")");
    ASSERT_TRUE(console.wait_for("adlayer>", 2)) << console.screen();
    console.type("advance_to(1000)");  // minutes of work at N = 4000
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    console.ctrl_c();
    ASSERT_TRUE(console.wait_for("interrupted at t~ = ", 1, 30)) << console.screen();
    console.type("print(string.format(\"now %.3f\", time()))");
    ASSERT_TRUE(console.wait_for("\nnow ")) << console.screen();  // the output, not the typing
    const std::string s = console.screen();
    const double now = std::atof(s.substr(s.rfind("\nnow ") + 5).c_str());
    EXPECT_GT(now, 0.0) << s;   // it ran
    EXPECT_LT(now, 1000.0) << s;  // and stopped early, the session alive with its state
    console.type("for i = 1, 2 do");
    console.ctrl_c();  // at the prompt: drops the unfinished chunk
    console.type("print(\"fresh\")");
    ASSERT_TRUE(console.wait_for("fresh\n")) << console.screen();
  }
  std::ifstream in(history);
  std::stringstream saved;
  saved << in.rdbuf();
  EXPECT_NE(saved.str().find("advance_to(1000)"), std::string::npos) << saved.str();
  EXPECT_NE(saved.str().find("print(\"fresh\")"), std::string::npos) << saved.str();
}

// Every shipped scene ends in a state from which the console goes on: advance(0.5) after it
// runs without error (the teaching scene's movie callback ends with its movie).
class SceneThenConsole : public ::testing::TestWithParam<std::string> {};

TEST_P(SceneThenConsole, AdvancesHalfAUnitAfterTheScene) {
  const auto dir = unique_temp_dir("scene_console_" + GetParam());
  std::filesystem::create_directories(dir);
  const std::string scene = std::string(ADL_SOURCE_DIR) + "/scenes/" + GetParam() + ".lua";
  const auto r = run_adlayer("console " + scene + " --out " + dir.string() +
                                 " --set sph_particles=200 --set fd_points=400",
                             "t0 = time()\nadvance(0.5)\nprint(string.format('advanced %.3f', time() - t0))\n");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("error"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("advanced 0.500"), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(Scenes, SceneThenConsole,
                         ::testing::Values("fig1", "fig2", "fig3", "hard_cases", "ion_escape",
                                           "teaching", "thermal"));
