#include "run_display.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "llmbt/bt/render.hpp"
#include "llmbt/bt/xml.hpp"
#include "llmbt/render/graphviz.hpp"

namespace llmbt::app {
namespace fs = std::filesystem;

namespace {
// Trees larger than this are summed up in one line on the terminal, not drawn node by node.
constexpr std::size_t kMostPrintedNodes = 300;
}  // namespace

Display::Display(bool quiet, std::string out_dir, RunReport* report)
    : quiet_(quiet),
      live_(!quiet && isatty(STDERR_FILENO)),
      out_(std::move(out_dir)),
      report_(report) {}

std::string Display::picture(const bt::Tree& tree, bt::NodeId failed) {
  if (tree.size() > render::kMostPictureNodes) return too_large_to_draw(tree);
  std::set<bt::NodeId> now;
  tree.visit([&](const bt::Node& n, int) { now.insert(n.id()); });
  bt::RenderOptions options;
  if (!seen_.empty())
    options.highlight = [this, failed](const bt::Node& n) {
      const bool added = seen_.count(n.id()) == 0;
      const bool expanded = n.id() == failed && n.parent() && seen_.count(n.parent()->id()) == 0;
      return added || expanded;
    };
  std::string svg = render::render_graphviz(bt::to_dot(tree, options), "svg");
  seen_ = std::move(now);
  return svg;
}

void Display::on_tick(std::uint64_t tick, const bt::Tree& tree, const std::string& action) {
  if (!live_) return;
  std::cerr << "\r\033[K tick " << tick << " │ " << (action.empty() ? "—" : action) << " │ "
            << tree.size() << " nodes │ " << updates_ << " updates" << std::flush;
}

void Display::on_event(std::uint64_t tick, const world::WorldEvent& e) {
  if (report_) report_->events.push_back({tick, e.kind, e.text, e.type()});
  clear_line();
  if (!quiet_)
    std::cout << "tick " << tick << ": " << e.type() << " " << e.kind << ": " << e.text << "\n";
}

void Display::on_update(std::uint64_t tick, const bt::Tree& tree,
                        const update::TreeUpdate& update) {
  ++updates_;
  save(tree);
  const std::string what = update::describe(update, tree);
  if (report_) report_->updates.push_back({tick, what, picture(tree, update.failed)});
  if (quiet_) return;
  clear_line();
  bt::RenderOptions options;
  options.color = isatty(STDOUT_FILENO) != 0;
  std::cout << "update " << updates_ << " at tick " << tick << ": " << what << "\n";
  // Printing every tree of a run that grows to thousands of nodes took minutes.
  if (tree.size() <= kMostPrintedNodes)
    std::cout << bt::to_text(tree, options);
  else
    std::cout << "  (a tree of " << tree.size() << " nodes, not printed"
              << (out_.empty() ? "" : "; its XML is in " + out_) << ")\n";
}

void Display::save(const bt::Tree& tree) {
  if (out_.empty()) return;
  char name[32];
  std::snprintf(name, sizeof name, "tree_%03d", updates_);
  const fs::path base = fs::path(out_) / name;
  write_file_atomically(base.string() + ".xml", bt::write_xml(tree));
  write_file_atomically(base.string() + ".svg",
                        tree.size() > render::kMostPictureNodes
                            ? too_large_to_draw(tree)
                            : render::render_graphviz(bt::to_dot(tree), "svg"));
}

void Display::clear_line() {
  if (live_) std::cerr << "\r\033[K" << std::flush;
}

std::string too_large_to_draw(const bt::Tree& tree) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"520\" height=\"40\"><text x=\"8\" "
         "y=\"25\" font-family=\"sans-serif\" font-size=\"14\">a tree of " +
         std::to_string(tree.size()) + " nodes: too large to draw (see its XML)</text></svg>\n";
}

}  // namespace llmbt::app
