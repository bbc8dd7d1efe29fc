// Movies as animations (issue 15, item 5): the frames of `--movie` are evenly spaced in t~
// (--frame-count, --frame-dt, the default length), ffprobe counts what was asked, the frame
// times are listed beside the movie, the colours survive the encoding, and a failing ffmpeg
// is exit 1 with its message and no file under the movie's name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "render/movie.hpp"
#include "render/output.hpp"
#include "tests/files.hpp"
#include "tests/run_binary.hpp"

namespace {
namespace fs = std::filesystem;
using adl::testing::CommandResult;
using adl::render::find_executable;

constexpr double kTimeTolerance = 1e-9;  // t~: the frame times are products k dt, not sums

bool have_ffmpeg() { return !find_executable("ffmpeg").empty() && !find_executable("ffprobe").empty(); }

CommandResult run(const std::string& args, const std::string& env = "") {
  return adl::testing::run_command((env.empty() ? "" : "/usr/bin/env " + env + " ") + ADL_BINARY +
                                   " " + args);
}

// The t~ column of M_frames.csv ("frame,t_tilde,t_yr").
std::vector<double> frame_times(const fs::path& csv) {
  std::ifstream f(csv);
  std::string line;
  std::getline(f, line);
  EXPECT_EQ(line, "frame,t_tilde,t_yr");
  std::vector<double> t;
  while (std::getline(f, line)) {
    std::stringstream row(line);
    std::string frame, tt;
    std::getline(row, frame, ',');
    std::getline(row, tt, ',');
    EXPECT_EQ(std::stol(frame), long(t.size()));
    t.push_back(std::stod(tt));
  }
  return t;
}

// The time column of a movie's frames is t0 + k dt.
void expect_evenly_spaced(const std::vector<double>& t, double t0, double dt) {
  for (size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(t[k], t0 + double(k) * dt, kTimeTolerance) << k;
}

const char* kFd = "fd --set fd_points=200 --times 0.5,1 --size 160x96 ";

TEST(Movie, FrameCountGivesThatManyFramesEvenlySpacedFromStartToEnd) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path d = adl::testing::unique_temp_dir("movie_count");
  const CommandResult r = run(std::string(kFd) + "--out " + d.string() + " --movie " +
                              (d / "m.mp4").string() + " --frame-count 11");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(adl::testing::movie_frame_count(d / "m.mp4"), 11);
  const std::vector<double> t = frame_times(d / "m_frames.csv");
  ASSERT_EQ(t.size(), 11u);
  expect_evenly_spaced(t, 0.0, 0.1);
  EXPECT_EQ(t.back(), 1.0);  // the last output time itself
  fs::remove_all(d);
}

TEST(Movie, FrameDtSpacesTheFramesByItUpToTheLastOutputTime) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path d = adl::testing::unique_temp_dir("movie_dt");
  const CommandResult r = run(std::string(kFd) + "--out " + d.string() + " --movie " +
                              (d / "m.mp4").string() + " --frame-dt 0.3 --frames " +
                              (d / "png").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(adl::testing::movie_frame_count(d / "m.mp4"), 4);  // t~ = 0, 0.3, 0.6, 0.9
  const std::vector<double> t = frame_times(d / "m_frames.csv");
  ASSERT_EQ(t.size(), 4u);
  expect_evenly_spaced(t, 0.0, 0.3);
  // the PNGs are the same frames, with their times listed too
  EXPECT_TRUE(fs::exists(d / "png" / "fd_00003.png"));
  EXPECT_FALSE(fs::exists(d / "png" / "fd_00004.png"));
  EXPECT_EQ(frame_times(d / "png" / "fd_frames.csv"), t);
  // the output times are still written where they were asked
  EXPECT_TRUE(fs::exists(d / "fd_t0.5.csv"));
  EXPECT_TRUE(fs::exists(d / "fd_t1.csv"));
  fs::remove_all(d);
}

TEST(Movie, DefaultIsFiveSecondsAtTheFrameRateNotOneFramePerOutputTime) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path d = adl::testing::unique_temp_dir("movie_default");
  const CommandResult r = run(std::string(kFd) + "--out " + d.string() + " --movie " +
                              (d / "m.mp4").string() + " --fps 10");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(adl::testing::movie_frame_count(d / "m.mp4"), 50);  // 5 s x 10 fps, two outputs
  const std::vector<double> t = frame_times(d / "m_frames.csv");
  ASSERT_EQ(t.size(), 50u);
  expect_evenly_spaced(t, 0.0, 1.0 / 49);
  fs::remove_all(d);
}

// The SPH lands on each frame time (as on an output time): frames evenly spaced in t~,
// not every K steps.
TEST(Movie, SphFramesAreEvenlySpacedInTime) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path d = adl::testing::unique_temp_dir("movie_sph");
  const CommandResult r = run("sph --set sph_particles=200 --times 0.04 --size 160x96 --out " +
                              d.string() + " --movie " + (d / "s.mp4").string() + " --frame-count 9");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(adl::testing::movie_frame_count(d / "s.mp4"), 9);
  const std::vector<double> t = frame_times(d / "s_frames.csv");
  ASSERT_EQ(t.size(), 9u);
  expect_evenly_spaced(t, 0.0, 0.005);
  fs::remove_all(d);
}

// A scene's timed movie: a frame at movie_start and every frame_dt after it, until
// movie_stop() (which returns the count and writes the frame times).
TEST(Movie, SceneMovieWithFrameDtIsEvenlySpacedFromItsStart) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path d = adl::testing::unique_temp_dir("movie_scene");
  fs::create_directories(d);
  const fs::path scene = d / "m.lua";
  std::ofstream(scene) << "set('sph_particles', 200)\nsolver('sph')\nframe_size(160, 96)\n"
                          "advance_to(0.01)\nmovie_start('m.mp4', 25, 'profiles', 0.0075)\n"
                          "advance_to(0.04)\nprint('frames=' .. movie_stop())\nadvance_to(0.05)\n";
  const CommandResult r = run("run " + scene.string() + " --quiet --out " + d.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("frames=5"), std::string::npos) << r.output;  // 0.01 + k 0.0075, k <= 4
  EXPECT_EQ(adl::testing::movie_frame_count(d / "m.mp4"), 5);
  const std::vector<double> t = frame_times(d / "m_frames.csv");
  ASSERT_EQ(t.size(), 5u);
  expect_evenly_spaced(t, 0.01, 0.0075);
  fs::remove_all(d);
}

// Flat frames of the palette's colours come back from the H.264 movie within a few levels
// (BT.709 limited range, tagged, so ffmpeg decodes with the matrix it was encoded with).
TEST(Movie, ColoursSurviveTheEncoding) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path d = adl::testing::unique_temp_dir("movie_colour");
  fs::create_directories(d);
  const int w = 64, h = 48;
  const uint8_t colours[][3] = {{213, 94, 0}, {0, 114, 178}, {255, 255, 255}, {0, 0, 0}, {240, 228, 66}};
  {
    adl::render::MovieWriter m((d / "c.mp4").string(), w, h);
    for (const auto& c : colours) {
      adl::render::Image im{w, h, std::vector<uint8_t>(size_t(w) * h * 4, 255)};
      for (size_t i = 0; i < im.rgba.size(); i += 4) im.rgba[i] = c[0], im.rgba[i + 1] = c[1], im.rgba[i + 2] = c[2];
      m.add(im);
    }
    m.finish();
  }
  const std::string cmd = "ffmpeg -v error -i '" + (d / "c.mp4").string() + "' -f rawvideo -pix_fmt rgb24 -";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::vector<uint8_t> rgb(size_t(w) * h * 3);
  constexpr int kLevels = 4;  // of 255: chroma rounding and H.264 quantisation of a flat frame
  for (const auto& c : colours) {
    ASSERT_EQ(std::fread(rgb.data(), 1, rgb.size(), p), rgb.size());
    const size_t centre = (size_t(h / 2) * w + w / 2) * 3;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(int(rgb[centre + k]), int(c[k]), kLevels) << int(c[0]) << " channel " << k;
  }
  pclose(p);
  fs::remove_all(d);
}

// A stand-in for ffmpeg that reads a little, writes part of a movie into its output file
// (the last argument), says why it fails and exits 1.
fs::path failing_ffmpeg(const fs::path& bin, bool reads) {
  fs::create_directories(bin);
  const fs::path tool = bin / "ffmpeg";
  std::ofstream(tool) << "#!/bin/sh\n"
                      << (reads ? "head -c 100000 > /dev/null\n" : "")
                      << "for last; do :; done\n"
                      << "printf 'partial' > \"$last\"\n"
                      << "echo 'fake-ffmpeg: No space left on device' >&2\n"
                      << "exit 1\n";
  fs::permissions(tool, fs::perms::owner_all);
  return tool;
}

TEST(Movie, FailingFfmpegExitsOneWithItsMessageAndLeavesNoMovie) {
  for (bool reads : {true, false}) {
    const fs::path d = adl::testing::unique_temp_dir(reads ? "movie_fail_reads" : "movie_fail_dies");
    failing_ffmpeg(d / "bin", reads);
    const CommandResult r = run(std::string(kFd) + "--out " + d.string() + " --movie " +
                                    (d / "m.mp4").string() + " --frame-count 20",
                                "PATH=" + (d / "bin").string() + ":/usr/bin:/bin");
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("fake-ffmpeg: No space left on device"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--movie: " + (d / "m.mp4").string() + " was not written"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(d / "m.mp4")) << "a partial movie under the final name";
    EXPECT_FALSE(fs::exists(d / "m_frames.csv"));
    EXPECT_EQ(adl::testing::temporaries_in(d), 0) << "the temporary is left";
    EXPECT_TRUE(fs::exists(d / "fd_summary.csv")) << r.output;  // the run's tables are kept
    fs::remove_all(d);
  }
}

// A writer destroyed without finish() (a run that failed) leaves no movie.
TEST(Movie, AbandonedMovieLeavesNoFile) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg not installed";
  const fs::path d = adl::testing::unique_temp_dir("movie_abandon");
  fs::create_directories(d);
  {
    adl::render::MovieWriter m((d / "a.mp4").string(), 32, 32);
    m.add(adl::render::Image{32, 32, std::vector<uint8_t>(32 * 32 * 4, 128)});
  }
  EXPECT_FALSE(fs::exists(d / "a.mp4"));
  EXPECT_EQ(adl::testing::temporaries_in(d), 0);
  fs::remove_all(d);
}

// The queue is bounded: many frames through a tiny queue all arrive, in order of count.
TEST(Movie, BoundedQueueDeliversEveryFrame) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg/ffprobe not installed";
  const fs::path d = adl::testing::unique_temp_dir("movie_queue");
  fs::create_directories(d);
  adl::render::MovieOptions options;
  options.queue_frames = 1;
  adl::render::MovieWriter m((d / "q.mp4").string(), 33, 17, options);  // odd: padded
  for (int i = 0; i < 40; ++i)
    m.add(adl::render::Image{33, 17, std::vector<uint8_t>(33 * 17 * 4, uint8_t(6 * i))});
  m.finish();
  EXPECT_EQ(m.frames(), 40);
  EXPECT_EQ(adl::testing::movie_frame_count(d / "q.mp4"), 40);
  fs::remove_all(d);
}

}  // namespace
