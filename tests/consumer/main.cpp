// Loads the installed example tree, ticks it once with a trivial executor, prints it and draws
// it (the render component, through llmbt::llmbt).
#include <iostream>

#include "llmbt/bt/render.hpp"
#include "llmbt/bt/xml.hpp"
#include "llmbt/render/graphviz.hpp"

class NothingHolds : public llmbt::bt::LeafExecutor {
 public:
  bool check(const llmbt::bt::Condition&) override { return false; }
  llmbt::bt::Status start(const llmbt::bt::Action&) override { return llmbt::bt::Status::Running; }
  llmbt::bt::Status resume(const llmbt::bt::Action&) override { return llmbt::bt::Status::Running; }
  void halt(const llmbt::bt::Action&) override {}
};

int main() {
  auto loaded =
      llmbt::bt::read_xml_file(std::string(LLMBT_DATA_DIR) + "/trees/paper_hard_case.xml");
  NothingHolds executor;
  const auto status = loaded.tree.tick(executor);
  std::cout << llmbt::bt::to_text(loaded.tree);
  const std::string svg = llmbt::render::render_graphviz(llmbt::bt::to_dot(loaded.tree), "svg");
  // Nothing holds, so the first HandEmpty fails the root.
  return status == llmbt::bt::Status::Failure && loaded.tree.failure_cause() &&
                 svg.find("<svg") != std::string::npos
             ? 0
             : 1;
}
