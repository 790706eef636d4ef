// The HTML of `llmbt run --report` built from a RunReport directly: a physics world's pictures
// in it as inline PNG, captioned and in tick order, and nothing of them without pictures.
#include <gtest/gtest.h>

#include <string>

#include "../src/app/report.hpp"
#include "llmbt/render/html.hpp"

namespace {

using llmbt::app::RunReport;

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

RunReport a_run() {
  RunReport r;
  r.scene = "shelf";
  r.goals = {"On(box, shelf)"};
  r.verdict = "success";
  r.ticks = 40;
  r.events.push_back({12, "drop", "box fell", "disturbance"});
  return r;
}

TEST(RunReportHtml, ShowsThePhysicsPicturesInTickOrderWithTheirCaptions) {
  RunReport r = a_run();
  // Given out of order; the bytes stand for PNGs ("Man" and "Ma" in base64: "TWFu", "TWE=").
  r.frames.push_back({30, "Place(box, shelf) done", "Ma"});
  r.frames.push_back({5, "Pick(box) <begins>", "Man"});
  const std::string html = llmbt::app::run_report_html(r);
  EXPECT_EQ(count(html, "<img src=\"data:image/png;base64,"), 2u);
  const std::size_t first = html.find("tick 5: Pick(box) &lt;begins&gt;</figcaption>");
  const std::size_t second = html.find("tick 30: Place(box, shelf) done</figcaption>");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  EXPECT_LT(first, second);
  EXPECT_LT(html.find("data:image/png;base64,TWFu\""), first);
  EXPECT_LT(first, html.find("data:image/png;base64,TWE=\""));
  // Beside the events of the timeline, before the scene and the trees.
  EXPECT_LT(html.find("box fell"), first);
  EXPECT_LT(second, html.find("<h2>The tree</h2>"));
}

TEST(RunReportHtml, WithoutPicturesHasNoImage) {
  const std::string html = llmbt::app::run_report_html(a_run());
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(html.find("class=\"frames\""), std::string::npos);
  EXPECT_NE(html.find("box fell"), std::string::npos);
}

TEST(PngDataUri, IsBase64WithPadding) {
  using llmbt::render::png_data_uri;
  EXPECT_EQ(png_data_uri(""), "data:image/png;base64,");
  EXPECT_EQ(png_data_uri("M"), "data:image/png;base64,TQ==");
  EXPECT_EQ(png_data_uri("Ma"), "data:image/png;base64,TWE=");
  EXPECT_EQ(png_data_uri("Man"), "data:image/png;base64,TWFu");
  EXPECT_EQ(png_data_uri(std::string("\x89PNG\xff\x00", 6)), "data:image/png;base64,iVBOR/8A");
}

}  // namespace
