// Ticks, ranges and the text markup (measured with the real font atlas).
#include <gtest/gtest.h>

#include "render/frame.hpp"
#include "render/plot.hpp"
#include "render/text.hpp"

namespace adl::render {
namespace {

std::vector<double> majors(const std::vector<Tick>& ticks) {
  std::vector<double> v;
  for (const auto& t : ticks)
    if (t.major) v.push_back(t.value);
  return v;
}

TEST(RenderTicks, LinearTicksAreRoundAndInside) {
  EXPECT_EQ(majors(nice_ticks(-8, 8, false, 5)), (std::vector<double>{-5, 0, 5}));
  EXPECT_EQ(majors(nice_ticks(0, 1, false, 6)), (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  const auto t = nice_ticks(0, 0.7, false, 8);
  ASSERT_FALSE(t.empty());
  EXPECT_EQ(t.front().label, "0");
  EXPECT_EQ(t[2].label, "0.1");
  // The minus sign is U+2212.
  EXPECT_EQ(nice_ticks(-1, 1, false, 3).front().label, "\xE2\x88\x92" "1");
}

TEST(RenderTicks, LargeAndSmallValuesUseScientificLabels) {
  const auto t = nice_ticks(0, 3e5, false, 4);
  EXPECT_EQ(t.back().label, "3×10^{5}");
  const auto s = nice_ticks(0, 4e-4, false, 3);
  EXPECT_EQ(s[2].label, "2×10^{" "\xE2\x88\x92" "4}");
}

TEST(RenderTicks, LogTicksAreDecadesWithMinorTicks) {
  const auto t = nice_ticks(1e-5, 2, true, 8);
  EXPECT_EQ(majors(t).size(), 6u);  // 1e-5 .. 1
  EXPECT_EQ(t.front().label, "10^{" "\xE2\x88\x92" "5}");
  size_t minors = 0;
  for (const auto& x : t) minors += !x.major;
  EXPECT_EQ(minors, 5u * 8 + 1);  // 2..9 in each decade, and 2 after 10^0
  // Many decades: every other decade labelled.
  const auto wide = nice_ticks(1e-20, 1e-4, true, 6);
  EXPECT_LE(majors(wide).size(), 9u);
}

TEST(RenderTicks, RangesComeFromDataWithAMarginOrFromTheAxis) {
  const std::vector<double> v{1, 3};
  Axis linear;
  double lo, hi;
  axis_range(linear, {&v}, lo, hi);
  EXPECT_LT(lo, 1);
  EXPECT_GT(hi, 3);
  Axis fixed;
  fixed.min = 0, fixed.max = 10;
  axis_range(fixed, {&v}, lo, hi);
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 10);
  const std::vector<double> with_zero{0, 1e-3, 1};
  Axis log;
  log.log = true;
  axis_range(log, {&with_zero}, lo, hi);
  EXPECT_GT(lo, 0);
  EXPECT_LT(lo, 1e-3);
}

TEST(RenderTicks, AxisMapsLinearAndLogValuesToPixels) {
  AxisMap lin{-8, 8, false, 100, 900};
  EXPECT_FLOAT_EQ(lin.to_pixel(0), 500);
  EXPECT_FLOAT_EQ(lin.to_pixel(8), 900);
  AxisMap log{1e-6, 1, true, 600, 0};  // a y axis: pixels grow downwards
  EXPECT_NEAR(log.to_pixel(1e-3), 300, 1e-3);
  EXPECT_NEAR(log.to_pixel(1e-6), 600, 1e-3);
  EXPECT_FALSE(log.valid(0));
  EXPECT_FALSE(log.valid(-1));
  EXPECT_TRUE(lin.valid(-1));
}

TEST(RenderText, MarkupAndCombiningMarksTakeNoExtraWidth) {
  Renderer keep_context(64, 64);  // an ImGui context with the fonts
  ImGuiIO& io = ImGui::GetIO();
  ASSERT_GE(io.Fonts->Fonts.Size, 4);
  const TextStyle style{io.Fonts->Fonts[1], io.Fonts->Fonts[3]};
  const float rho = measure_text(style, "ρ").x;
  EXPECT_GT(rho, 0);
  EXPECT_FLOAT_EQ(measure_text(style, "ρ̃").x, rho);  // the tilde sits on the rho
  // A subscript is narrower than the same letter at full size.
  const float vd = measure_text(style, "v_d").x, v_d_plain = measure_text(style, "vd").x;
  EXPECT_LT(vd, v_d_plain);
  EXPECT_GT(vd, measure_text(style, "v").x);
  // Braces group; plain style keeps the characters.
  EXPECT_FLOAT_EQ(measure_text(style, "10^{-3}").x, measure_text(style, "10^-^3").x);
  const TextStyle plain{io.Fonts->Fonts[1], io.Fonts->Fonts[3], false};
  EXPECT_GT(measure_text(plain, "v_d").x, measure_text(plain, "vd").x);
}

}  // namespace
}  // namespace adl::render
