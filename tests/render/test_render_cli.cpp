// The picture options of `adlayer fd` and `adlayer figures`, end to end through the
// binary: frames, last PNG, movie, determinism across runs, and refusal of bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <stb_image.h>

#include "render/output.hpp"
#include "tests/run_binary.hpp"

namespace {
namespace fs = std::filesystem;

using Result = adl::testing::CommandResult;

// adlayer ARGS, with the environment variables `env` ("NAME=VALUE ...") when given.
Result run(const std::string& args, const std::string& env = "") {
  return adl::testing::run_command((env.empty() ? "" : "/usr/bin/env " + env + " ") + ADL_BINARY +
                                   " " + args);
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("adl_render_cli_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

std::string read_file(const fs::path& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

bool png_size(const fs::path& path, int& w, int& h) {
  int n = 0;
  return stbi_info(path.string().c_str(), &w, &h, &n) == 1;
}

const char* kFd = "fd --set fd_points=200 --times 0,0.5,1 ";

TEST(RenderCli, FdWritesFramesLastPngAndMovie) {
  const fs::path d = temp_dir("fd");
  const Result r = run(std::string(kFd) + "--out " + d.string() + " --frames " + (d / "frames").string() +
                       " --png " + (d / "last.png").string() + " --movie " + (d / "fd.mp4").string() +
                       " --size 320x180 --layout full --frame-count 3");  // t~ = 0, 0.5, 1
  // without ffmpeg the movie fails: the other outputs are written and the run exits 1
  const bool have_ffmpeg = !adl::render::find_executable("ffmpeg").empty();
  ASSERT_EQ(r.code, have_ffmpeg ? 0 : 1) << r.output;
  for (const char* f : {"fd_00000.png", "fd_00001.png", "fd_00002.png"})
    EXPECT_TRUE(fs::is_regular_file(d / "frames" / f)) << f;
  EXPECT_FALSE(fs::exists(d / "frames" / "fd_00003.png"));
  int w = 0, h = 0;
  ASSERT_TRUE(png_size(d / "last.png", w, h));
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 180);
  // The last frame is the last PNG of the sequence, byte for byte.
  EXPECT_EQ(read_file(d / "last.png"), read_file(d / "frames" / "fd_00002.png"));
  EXPECT_NE(read_file(d / "frames" / "fd_00000.png"), read_file(d / "frames" / "fd_00002.png"));
  if (!adl::render::find_executable("ffprobe").empty()) {
    EXPECT_EQ(adl::testing::movie_frame_count(d / "fd.mp4"), 3);
  } else {
    EXPECT_NE(r.output.find("going on without the movie"), std::string::npos) << r.output;
  }
  fs::remove_all(d);
}

TEST(RenderCli, SameRunGivesByteIdenticalPng) {
  const fs::path d = temp_dir("det");
  for (const char* name : {"a.png", "b.png"}) {
    const Result r = run(std::string(kFd) + "--out " + d.string() + " --png " + (d / name).string() +
                         " --size 480x270 --units physical");
    ASSERT_EQ(r.code, 0) << r.output;
  }
  EXPECT_EQ(read_file(d / "a.png"), read_file(d / "b.png"));
  const Result tilde = run(std::string(kFd) + "--out " + d.string() + " --png " + (d / "c.png").string() +
                           " --size 480x270");
  ASSERT_EQ(tilde.code, 0) << tilde.output;
  EXPECT_NE(read_file(d / "a.png"), read_file(d / "c.png"));  // other axes
  fs::remove_all(d);
}

// the run goes on (its tables and the --png are written), then exits 1: the movie failed
TEST(RenderCli, MissingFfmpegIsAMessageTheRunGoesOnAndExitsOne) {
  const fs::path d = temp_dir("noffmpeg");
  fs::create_directories(d / "empty_bin");
  const Result r = run(std::string(kFd) + "--out " + d.string() + " --movie " + (d / "m.mp4").string() +
                           " --png " + (d / "last.png").string() + " --size 160x120",
                       "PATH=" + (d / "empty_bin").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("'ffmpeg' was not found on PATH"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--movie: " + (d / "m.mp4").string() + " was not written"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("apt-get install ffmpeg"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d / "m.mp4"));
  EXPECT_TRUE(fs::is_regular_file(d / "last.png"));
  fs::remove_all(d);
}

struct BadOption {
  std::string args, must_mention;
};
class RenderCliRejects : public ::testing::TestWithParam<BadOption> {};

TEST_P(RenderCliRejects, BadPictureOptionsNameTheOptionAndTheAllowedValues) {
  const fs::path d = temp_dir("bad");
  const Result r = run(std::string(kFd) + "--out " + d.string() + " " + GetParam().args);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(GetParam().must_mention), std::string::npos) << r.output;
  fs::remove_all(d);
}

INSTANTIATE_TEST_SUITE_P(
    Options, RenderCliRejects,
    ::testing::Values(BadOption{"--size 10x10 --png x.png", "--size: '10x10'"},
                      BadOption{"--size wide --png x.png", "WxH"},
                      BadOption{"--layout fancy --png x.png", "allowed are profiles, particles"},
                      BadOption{"--units si --png x.png", "allowed are tilde, physical"},
                      BadOption{"--fps 0 --movie m.mp4", "--fps"},
                      BadOption{"--movie m.avi", "must end in .mp4"},
                      BadOption{"--frame-every 5 --png x.png", "evenly spaced in t~"},
                      BadOption{"--frame-dt 0 --movie m.mp4", "--frame-dt: '0' is not allowed"},
                      BadOption{"--frame-dt 1e-6 --movie m.mp4", "more than 100000 frames"},
                      BadOption{"--frame-dt 0.1 --frame-count 5 --movie m.mp4", "at most one"},
                      BadOption{"--frame-count 0 --movie m.mp4", "--frame-count"}));

TEST(RenderCli, FiguresCommandWritesFig1AndFig2) {
  const fs::path d = temp_dir("figures");
  const Result r = run("figures --set fd_points=200 --out " + d.string() + " --size 400x300");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"fig1.png", "fig2.png"}) {
    int w = 0, h = 0;
    ASSERT_TRUE(png_size(d / f, w, h)) << f;
    EXPECT_EQ(w, 400);
    EXPECT_EQ(h, 300);
  }
  fs::remove_all(d);
}

}  // namespace
