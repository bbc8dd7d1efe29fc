// Determinism (byte-identical frames and PNGs), PNG files and sequences, and movies
// through ffmpeg (frame count by ffprobe), or the message when ffmpeg is missing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <stb_image.h>

#include "render/frame.hpp"
#include "render/output.hpp"
#include "tests/render/sample_frames.hpp"

namespace adl::render {
namespace {
namespace fs = std::filesystem;

std::string scratch_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("adl_render_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

TEST(RenderDeterminism, SameStateGivesByteIdenticalFrames) {
  const FrameData a = testing::sample_frame(1000);
  const FrameData b = testing::sample_frame(1000, 0.7);
  Renderer r(1280, 720);
  for (Layout layout : {Layout::Full, Layout::Profiles, Layout::Particles, Layout::PaperFig1}) {
    const std::vector<uint8_t> first = r.render(a, layout).rgba;
    const std::vector<uint8_t> second = r.render(a, layout).rgba;
    EXPECT_EQ(first, second) << layout_name(layout);
    // Another frame in between leaves no trace.
    const std::vector<uint8_t> other = r.render(b, layout).rgba;
    EXPECT_NE(first, other) << layout_name(layout);
    EXPECT_EQ(first, r.render(a, layout).rgba) << layout_name(layout);
  }
  // A fresh renderer (new GL and ImGui contexts) gives the same bytes.
  Renderer fresh(1280, 720);
  EXPECT_EQ(fresh.render(a, Layout::Full).rgba, r.render(a, Layout::Full).rgba);
}

TEST(RenderDeterminism, SameStateGivesByteIdenticalPngFiles) {
  const std::string dir = scratch_dir("png");
  const FrameData f = testing::sample_frame(200);
  {
    Renderer r(640, 360);
    write_png(dir + "/a.png", r.render(f, Layout::Full));
  }
  Renderer r(640, 360);
  write_png(dir + "/b.png", r.render(f, Layout::Full));
  const std::string a = read_file(dir + "/a.png"), b = read_file(dir + "/b.png");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  fs::remove_all(dir);
}

TEST(RenderOutput, PngHoldsTheRenderedPixels) {
  const std::string dir = scratch_dir("pixels");
  Renderer r(320, 200);
  const Image& im = r.render(testing::sample_frame(100), Layout::Profiles);
  write_png(dir + "/f.png", im);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load((dir + "/f.png").c_str(), &w, &h, &n, 4);
  ASSERT_NE(data, nullptr);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 200);
  EXPECT_TRUE(std::equal(im.rgba.begin(), im.rgba.end(), data));
  stbi_image_free(data);
  fs::remove_all(dir);
}

TEST(RenderOutput, UnwritablePngIsAnError) {
  Renderer r(64, 64);
  const FrameData blank;
  EXPECT_THROW(write_png("/nonexistent-dir/x.png", r.render(blank, Layout::Profiles)), OutputError);
}

TEST(RenderOutput, PngSequenceNumbersItsFrames) {
  const std::string dir = scratch_dir("seq") + "/frames";
  Renderer r(160, 120);
  PngSequence seq(dir);
  for (int i = 0; i < 3; ++i) seq.write(r.render(testing::sample_frame(50, 0.1 * i), Layout::Particles));
  seq.finish();
  EXPECT_EQ(seq.count(), 3);
  // The worker threads write what write_png writes.
  write_png(dir + "/direct.png", r.render(testing::sample_frame(50, 0.2), Layout::Particles));
  EXPECT_EQ(read_file(dir + "/direct.png"), read_file(dir + "/frame_00002.png"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/frame_00000.png"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/frame_00002.png"));
  EXPECT_FALSE(fs::exists(dir + "/frame_00003.png"));
  fs::remove_all(fs::path(dir).parent_path());
}

TEST(RenderOutput, PngSequenceReportsAFailedWrite) {
  const std::string dir = scratch_dir("seqfail") + "/frames";
  Renderer r(64, 64);
  const FrameData blank;
  PngSequence seq(dir);
  fs::remove_all(dir);  // the folder vanishes under the sequence
  seq.write(r.render(blank, Layout::Profiles));
  EXPECT_THROW(seq.finish(), OutputError);
  fs::remove_all(fs::path(dir).parent_path());
}

long probe_frame_count(const std::string& movie) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=nb_read_frames -of csv=p=0 '" + movie + "'";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  long n = -1;
  if (std::fscanf(p, "%ld", &n) != 1) n = -1;
  pclose(p);
  return n;
}

TEST(RenderMovie, MovieHasTheExpectedFrameCountOrTheMissingFfmpegMessage) {
  const std::string dir = scratch_dir("movie");
  if (find_executable("ffmpeg").empty()) {
    try {
      MovieWriter m(dir + "/m.mp4", 320, 240);
      FAIL() << "a movie writer without ffmpeg";
    } catch (const OutputError& e) {
      EXPECT_NE(std::string(e.what()).find("apt-get install ffmpeg"), std::string::npos);
    }
    GTEST_SKIP() << "ffmpeg is not installed: checked the message only";
  }
  ASSERT_FALSE(find_executable("ffprobe").empty()) << "ffmpeg without ffprobe";
  // An odd size too: ffmpeg pads it to the even size yuv420p needs.
  for (auto [w, h] : {std::pair{320, 240}, std::pair{321, 241}}) {
    Renderer r(w, h);
    const std::string path = dir + "/m" + std::to_string(w) + ".mp4";
    MovieWriter movie(path, w, h, {12, "ffmpeg"});
    for (int i = 0; i < 17; ++i) movie.add(r.render(testing::sample_frame(100, 0.05 * i), Layout::Full));
    movie.finish();
    EXPECT_EQ(movie.frames(), 17);
    EXPECT_EQ(probe_frame_count(path), 17) << path;
  }
  fs::remove_all(dir);
}

TEST(RenderMovie, MissingFfmpegIsAClearMessage) {
  try {
    MovieWriter m("/tmp/never.mp4", 320, 240, {10, "adl-no-such-ffmpeg"});
    FAIL();
  } catch (const OutputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'adl-no-such-ffmpeg' was not found"), std::string::npos) << msg;
    EXPECT_NE(msg.find("apt-get install ffmpeg"), std::string::npos) << msg;
  }
}

TEST(RenderMovie, EncoderThatDiesIsAnErrorNotACrash) {
  // 'false' exits at once without reading: the writes fail with EPIPE, not SIGPIPE.
  const std::string tool = find_executable("false");
  ASSERT_FALSE(tool.empty());
  Renderer r(64, 64);
  const FrameData blank;
  const Image& im = r.render(blank, Layout::Profiles);
  MovieWriter m("/tmp/never.mp4", 64, 64, {10, tool});
  bool failed = false;
  try {
    for (int i = 0; i < 200 && !failed; ++i) m.add(im);  // 3 MB: more than a pipe buffer
    m.finish();
  } catch (const OutputError&) {
    failed = true;
  }
  EXPECT_TRUE(failed);
}

TEST(RenderMovie, FrameOfAnotherSizeIsRejected) {
  if (find_executable("ffmpeg").empty()) GTEST_SKIP() << "ffmpeg is not installed";
  const std::string dir = scratch_dir("size");
  Renderer r(64, 64);
  const FrameData blank;
  MovieWriter m(dir + "/s.mp4", 128, 128);
  EXPECT_THROW(m.add(r.render(blank, Layout::Profiles)), OutputError);
  m.add(Image{128, 128, std::vector<uint8_t>(128 * 128 * 4, 255)});
  m.finish();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace adl::render
