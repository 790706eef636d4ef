// Pictures of a tree: DOT shapes and colors by status, SVG and PNG through Graphviz, text.
#include <gtest/gtest.h>

#include "llmbt/bt/render.hpp"
#include "llmbt/render/graphviz.hpp"
#include "scripted_executor.hpp"

namespace llmbt::bt {
namespace {

// → [ ? [ On(a, p), → [ Holding(a), Place(a, p) ] ] ]  after one tick with Holding(a) true.
Tree ticked_tree() {
  Tree tree(sequence(fallback(condition("On", {{"object", "a"}, {"place", "p"}}),
                              sequence(condition("Holding", {{"object", "a"}}),
                                       action("Place", {{"object", "a"}, {"place", "p"}})))));
  test::ScriptedExecutor ex;
  ex.truth["Holding(a)"] = true;
  ex.scripts["Place(a, p)"] = {3, Status::Success};
  tree.tick(ex);
  return tree;
}

std::string line_of(const std::string& dot, const std::string& needle) {
  const auto at = dot.find(needle);
  if (at == std::string::npos) return "";
  const auto begin = dot.rfind('\n', at) + 1;
  return dot.substr(begin, dot.find('\n', at) - begin);
}

TEST(Dot, ShapesAndColorsFollowKindAndStatus) {
  const std::string dot = to_dot(ticked_tree());
  EXPECT_NE(line_of(dot, "label=\"On(a, p)\"").find("shape=ellipse"), std::string::npos);
  EXPECT_NE(line_of(dot, "label=\"On(a, p)\"").find("#f5a3a3"), std::string::npos);    // failure
  EXPECT_NE(line_of(dot, "label=\"Holding(a)\"").find("#9be7a8"), std::string::npos);  // success
  EXPECT_NE(line_of(dot, "label=\"Place(a, p)\"").find("shape=box"), std::string::npos);
  EXPECT_NE(line_of(dot, "label=\"Place(a, p)\"").find("#ffe27a"), std::string::npos);  // running
  EXPECT_NE(line_of(dot, "label=\"→\"").find("shape=box"), std::string::npos);
  EXPECT_NE(line_of(dot, "label=\"?\"").find("shape=box"), std::string::npos);
  EXPECT_NE(dot.find("ordering=out"), std::string::npos);  // children stay left to right
  ASSERT_NE(dot.find("n1 -> n2;"), std::string::npos);
  ASSERT_NE(dot.find("n2 -> n3;"), std::string::npos);
  EXPECT_LT(dot.find("n2 -> n3;"), dot.find("n2 -> n4;"));
}

TEST(Dot, IdleNodesAreGreyAndLabelsAreEscaped) {
  Tree tree(sequence(condition("Says", {{"text", "say \"hi\" \\ bye"}})));
  const std::string dot = to_dot(tree);
  EXPECT_NE(dot.find(R"x(label="Says(say \"hi\" \\ bye)")x"), std::string::npos);
  EXPECT_NE(line_of(dot, "Says").find("#eeeeee"), std::string::npos);
}

TEST(Dot, OptionsChangeLabelsAndHighlight) {
  Tree tree = ticked_tree();
  RenderOptions options;
  options.label = [](const Leaf& leaf) { return leaf.type() + " of the red block"; };
  options.highlight = [](const Node& n) { return n.kind() == NodeKind::Action; };
  options.show_ids = true;
  const std::string dot = to_dot(tree, options);
  EXPECT_NE(line_of(dot, "Place of the red block #6").find("penwidth=3"), std::string::npos);
  EXPECT_EQ(line_of(dot, "Holding of the red block").find("penwidth"), std::string::npos);
}

TEST(Graphviz, RendersSvgAndPng) {
  const std::string dot = to_dot(ticked_tree());
  const std::string svg = render::render_graphviz(dot, "svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("Holding(a)"), std::string::npos);
  EXPECT_NE(svg.find("<ellipse"), std::string::npos);
  const std::string png = render::render_graphviz(dot, "png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
  EXPECT_THROW(render::render_graphviz(dot, "gif"), std::invalid_argument);
  EXPECT_THROW(render::render_graphviz("digraph {", "svg"), std::runtime_error);
}

TEST(Text, ShowsStructureKindsAndStatuses) {
  EXPECT_EQ(to_text(ticked_tree()),
            "→ ⟳\n"
            "└─ ? ⟳\n"
            "   ├─ On(a, p) ✗\n"
            "   └─ → ⟳\n"
            "      ├─ Holding(a) ✓\n"
            "      └─ [Place(a, p)] ⟳\n");
}

TEST(Text, IdsNamesAndColor) {
  auto root = sequence(condition("Clear", {{"place", "p"}}));
  root->set_name("goals");
  Tree tree(std::move(root));
  RenderOptions options;
  options.show_ids = true;
  EXPECT_EQ(to_text(tree, options), "→ goals #1\n└─ Clear(p) #2\n");
  options.color = true;
  EXPECT_NE(to_text(tree, options).find("\033[2m"), std::string::npos);  // idle: dim
}

}  // namespace
}  // namespace llmbt::bt
