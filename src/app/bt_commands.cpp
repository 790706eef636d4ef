// `llmbt bt check FILE.xml` and `llmbt bt render FILE.xml [-o OUT.svg|png|dot|xml|txt]`.
#include <unistd.h>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

#include "commands.hpp"
#include "llmbt/bt/render.hpp"
#include "llmbt/bt/xml.hpp"
#include "llmbt/error.hpp"
#include "llmbt/render/graphviz.hpp"

namespace llmbt::app {
namespace {

void check(const std::string& path) {
  const bt::LoadedTree loaded = bt::read_xml_file(path);
  std::map<bt::NodeKind, int> kinds;
  std::map<std::string, int> types;
  int depth = 0;
  std::vector<std::string> warnings;
  loaded.tree.visit([&](const bt::Node& node, int d) {
    ++kinds[node.kind()];
    depth = std::max(depth, d + 1);
    if (node.is_leaf()) ++types[static_cast<const bt::Leaf&>(node).type()];
    int actions = 0;
    for (const auto& child : node.children()) actions += child->kind() == bt::NodeKind::Action;
    // BehaviorTree.CPP 4 refuses a ReactiveSequence with two asynchronous action children.
    if (node.kind() == bt::NodeKind::Sequence && actions > 1)
      warnings.push_back("node #" + std::to_string(node.id()) + ": a ReactiveSequence with " +
                         std::to_string(actions) +
                         " action children; BehaviorTree.CPP 4 rejects it if they are "
                         "asynchronous");
  });
  std::cout << path << ": valid BehaviorTree.CPP v4 tree \"" << loaded.tree_id << "\", "
            << loaded.tree.size() << " nodes, depth " << depth << "\n  "
            << kinds[bt::NodeKind::Sequence] << " sequences, " << kinds[bt::NodeKind::Fallback]
            << " fallbacks, " << kinds[bt::NodeKind::Condition] << " conditions, "
            << kinds[bt::NodeKind::Action] << " actions\n  leaf types:";
  for (const auto& [type, count] : types) std::cout << " " << type << "×" << count;
  std::cout << "\n";
  for (const auto& w : warnings) std::cout << "  warning: " << w << "\n";
}

// The tree drawn by Graphviz; a picture it cannot draw (a PNG past cairo's largest bitmap) is
// the input's problem, said in one line.
std::string picture_of(const bt::Tree& tree, const bt::RenderOptions& options,
                       const std::string& format, const std::string& path) {
  try {
    return render::render_graphviz(bt::to_dot(tree, options), format);
  } catch (const std::runtime_error& e) {
    throw InputError(path, 0,
                     "the tree of " + std::to_string(tree.size()) + " nodes cannot be drawn as " +
                         format + " (" + e.what() + "); write .svg, .dot or .txt");
  }
}

void render(const std::string& path, const std::string& out, bool ids) {
  const bt::LoadedTree loaded = bt::read_xml_file(path);
  bt::RenderOptions options;
  options.show_ids = ids;
  if (out.empty()) {
    options.color = isatty(STDOUT_FILENO) != 0;
    std::cout << bt::to_text(loaded.tree, options);
    return;
  }
  const std::string ext = std::filesystem::path(out).extension().string();
  std::string content;
  if (ext == ".xml")
    content = bt::write_xml(loaded.tree, loaded.tree_id);
  else if (ext == ".dot")
    content = bt::to_dot(loaded.tree, options);
  else if ((ext == ".svg" || ext == ".png") && loaded.tree.size() > render::kMostPictureNodes)
    throw InputError(path, 0,
                     "the tree has " + std::to_string(loaded.tree.size()) +
                         " nodes; pictures are drawn for at most " +
                         std::to_string(render::kMostPictureNodes) +
                         " (render .txt, .dot or .xml)");
  else if (ext == ".svg" || ext == ".png")
    content = picture_of(loaded.tree, options, ext.substr(1), path);
  else if (ext == ".txt")
    content = bt::to_text(loaded.tree, options);
  else
    throw InputError(out, 0, "unknown output format '" + ext + "' (use .svg .png .dot .xml .txt)");
  write_file_atomically(out, content);
  std::cout << "wrote " << out << " (" << loaded.tree.size() << " nodes)\n";
}

}  // namespace

void add_bt_commands(CLI::App& app) {
  CLI::App* bt = app.add_subcommand("bt", "Behavior trees in BehaviorTree.CPP v4 XML");
  bt->require_subcommand(1);

  auto* check_cmd = bt->add_subcommand("check", "Validate a tree file and summarise it");
  auto check_path = std::make_shared<std::string>();
  check_cmd->add_option("FILE", *check_path, "BehaviorTree.CPP v4 XML file")->required();
  check_cmd->callback([check_path] { check(*check_path); });

  struct RenderArgs {
    std::string path, out;
    bool ids = false;
  };
  auto args = std::make_shared<RenderArgs>();
  auto* render_cmd = bt->add_subcommand(
      "render", "Draw a tree: SVG, PNG, DOT, normalized XML, or text (no -o: text on stdout)");
  render_cmd->add_option("FILE", args->path, "BehaviorTree.CPP v4 XML file")->required();
  render_cmd->add_option("-o,--output", args->out, "OUT.svg | .png | .dot | .xml | .txt");
  render_cmd->add_flag("--ids", args->ids, "show node ids");
  render_cmd->callback([args] { render(args->path, args->out, args->ids); });
}

}  // namespace llmbt::app
