#pragma once
// What `llmbt run` shows while BTs Update runs: a progress line on a terminal, the tree after
// every update, each tree as XML and SVG in --out, and the pictures of the HTML report.

#include <set>
#include <string>

#include "llmbt/update/update_loop.hpp"
#include "report.hpp"

namespace llmbt::app {

class Display : public update::Observer {
 public:
  // `quiet`: nothing on the terminal (--json). `out_dir` empty: no files. `report` may be null.
  Display(bool quiet, std::string out_dir, RunReport* report);

  // The picture of a tree for the report: the nodes added since the last picture outlined, and
  // so is the node `failed`, the condition they expand, where it now stands under a new node.
  std::string picture(const bt::Tree& tree, bt::NodeId failed = 0);
  // tree_NNN.xml and .svg in --out, NNN the updates so far.
  void save(const bt::Tree& tree);
  void clear_line();

  void on_tick(std::uint64_t tick, const bt::Tree& tree, const std::string& action) override;
  void on_event(std::uint64_t tick, const world::WorldEvent& e) override;
  void on_update(std::uint64_t tick, const bt::Tree& tree,
                 const update::TreeUpdate& update) override;

 private:
  bool quiet_;
  bool live_ = false;
  std::string out_;
  RunReport* report_;
  std::set<bt::NodeId> seen_;  // the nodes of the last tree pictured
  int updates_ = 0;
};

// The picture of a tree too large to lay out: a line that says so (its XML is beside it).
std::string too_large_to_draw(const bt::Tree& tree);

}  // namespace llmbt::app
