// The behavior-tree runtime: reactivity, halting, failure attribution, identity, mutations.
#include <gtest/gtest.h>

#include <set>
#include <tuple>
#include <vector>

#include "llmbt/bt/tree.hpp"
#include "scripted_executor.hpp"

namespace llmbt::bt {
namespace {

using test::ScriptedExecutor;

std::vector<Port> args(std::initializer_list<std::pair<const char*, const char*>> ports) {
  std::vector<Port> out;
  for (auto [name, value] : ports) out.push_back({name, value});
  return out;
}
std::unique_ptr<Condition> cond(const char* type, const char* object) {
  return condition(type, args({{"object", object}}));
}
std::unique_ptr<Action> act(const char* type, const char* object) {
  return action(type, args({{"object", object}}));
}
const Node& child(const Node& n, std::size_t i) { return *n.children().at(i); }

TEST(Tree, SequenceSucceedsWhenEveryChildSucceeds) {
  Tree tree(sequence(cond("Holding", "a"), cond("Clear", "p")));
  ScriptedExecutor ex;
  ex.truth = {{"Holding(a)", true}, {"Clear(p)", true}};
  EXPECT_EQ(tree.tick(ex), Status::Success);
  EXPECT_EQ(child(tree.root(), 1).status(), Status::Success);
  EXPECT_EQ(tree.failure_cause(), nullptr);
}

TEST(Tree, FallbackStopsAtFirstSuccessAndLeavesTheRestIdle) {
  Tree tree(fallback(cond("On", "a"), act("Pick", "a")));
  ScriptedExecutor ex;
  ex.truth["On(a)"] = true;
  EXPECT_EQ(tree.tick(ex), Status::Success);
  EXPECT_EQ(child(tree.root(), 1).status(), Status::Idle);
  EXPECT_TRUE(ex.log.empty());
}

TEST(Tree, ActionRunsOverSeveralTicks) {
  Tree tree(sequence(cond("HandEmpty", "r"), act("Pick", "a")));
  ScriptedExecutor ex;
  ex.truth["HandEmpty(r)"] = true;
  ex.scripts["Pick(a)"] = {3, Status::Success};
  EXPECT_EQ(tree.tick(ex), Status::Running);
  EXPECT_EQ(tree.tick(ex), Status::Running);
  EXPECT_EQ(tree.tick(ex), Status::Success);
  EXPECT_EQ(ex.log,
            (std::vector<std::string>{"start Pick(a)", "resume Pick(a)", "resume Pick(a)"}));
  EXPECT_EQ(tree.tick_count(), 3u);
}

// A condition that turns false while an action runs halts that action; when it holds again
// the branch runs again from the start.
TEST(Tree, ConditionTurningFalseHaltsTheRunningActionAndRerunsItsBranch) {
  Tree tree(fallback(cond("On", "a"), sequence(cond("Holding", "a"), act("Place", "a"))));
  ScriptedExecutor ex;
  ex.truth["Holding(a)"] = true;
  ex.scripts["Place(a)"] = {3, Status::Success};
  ASSERT_EQ(tree.tick(ex), Status::Running);
  const Node& place = child(child(tree.root(), 1), 1);
  EXPECT_EQ(place.status(), Status::Running);

  ex.truth["Holding(a)"] = false;  // the object dropped
  EXPECT_EQ(tree.tick(ex), Status::Failure);
  EXPECT_EQ(ex.count("halt Place(a)"), 1);
  EXPECT_EQ(place.status(), Status::Idle);
  ASSERT_NE(tree.failure_cause(), nullptr);
  EXPECT_EQ(tree.failure_cause()->label(), "Holding(a)");

  ex.truth["Holding(a)"] = true;  // picked again
  EXPECT_EQ(tree.tick(ex), Status::Running);
  EXPECT_EQ(ex.count("start Place(a)"), 2);
  EXPECT_EQ(tree.tick(ex), Status::Running);
  ex.truth["On(a)"] = true;  // goal reached: the running Place is no longer needed
  EXPECT_EQ(tree.tick(ex), Status::Success);
  EXPECT_EQ(ex.count("halt Place(a)"), 2);
}

// A higher-priority branch that starts running preempts the action running after it.
TEST(Tree, HigherPriorityBranchHaltsTheActionRunningAfterIt) {
  Tree tree(fallback(sequence(cond("Ready", "x"), act("Urgent", "x")),
                     sequence(act("Routine", "y"), act("Finish", "y"))));
  ScriptedExecutor ex;
  ex.scripts["Routine(y)"] = {5, Status::Success};
  ex.scripts["Urgent(x)"] = {5, Status::Success};
  ASSERT_EQ(tree.tick(ex), Status::Running);
  ASSERT_EQ(tree.tick(ex), Status::Running);
  const Node& routine = child(child(tree.root(), 1), 0);
  EXPECT_EQ(routine.status(), Status::Running);

  ex.truth["Ready(x)"] = true;
  EXPECT_EQ(tree.tick(ex), Status::Running);
  EXPECT_EQ(ex.count("halt Routine(y)"), 1);
  EXPECT_EQ(routine.status(), Status::Idle);
  EXPECT_EQ(child(tree.root(), 1).status(), Status::Idle);
  EXPECT_EQ(child(child(tree.root(), 0), 1).status(), Status::Running);
  EXPECT_EQ(ex.count("start Urgent(x)"), 1);
}

TEST(Tree, HaltStopsEveryRunningAction) {
  Tree tree(sequence(act("Move", "a")));
  ScriptedExecutor ex;
  ex.scripts["Move(a)"] = {9, Status::Success};
  tree.tick(ex);
  tree.halt();
  EXPECT_EQ(ex.count("halt Move(a)"), 1);
  EXPECT_EQ(tree.status(), Status::Idle);
  tree.halt();  // halting an idle tree tells nobody
  EXPECT_EQ(ex.count("halt Move(a)"), 1);
}

// Two equal conditions: the failure is attributed by identity, to the one that failed last.
TEST(Tree, FailureCauseIsFoundByIdentityAmongEqualConditions) {
  Tree tree(sequence(fallback(cond("Clear", "p"), cond("Ok", "p")), cond("Clear", "p")));
  ScriptedExecutor ex;
  ex.truth["Ok(p)"] = true;
  ASSERT_EQ(tree.tick(ex), Status::Failure);
  const Node& first = child(child(tree.root(), 0), 0);
  const Node& second = child(tree.root(), 1);
  ASSERT_NE(tree.failure_cause(), nullptr);
  EXPECT_EQ(tree.failure_cause()->id(), second.id());
  EXPECT_NE(tree.failure_cause()->id(), first.id());
  EXPECT_EQ(first.status(), Status::Failure);  // it failed too, but did not fail the root
}

TEST(Tree, FailureCauseOfAnExhaustedFallbackIsItsLastChildsCause) {
  Tree tree(fallback(cond("On", "a"), sequence(cond("Holding", "a"), act("Place", "a"))));
  ScriptedExecutor ex;
  ASSERT_EQ(tree.tick(ex), Status::Failure);
  EXPECT_EQ(tree.failure_cause()->label(), "Holding(a)");
  EXPECT_EQ(tree.failure_cause()->id(), child(child(tree.root(), 1), 0).id());
}

TEST(Tree, AFailedActionIsTheCause) {
  Tree tree(sequence(act("Pick", "a")));
  ScriptedExecutor ex;
  ex.scripts["Pick(a)"] = {2, Status::Failure};
  EXPECT_EQ(tree.tick(ex), Status::Running);
  EXPECT_EQ(tree.failure_cause(), nullptr);
  EXPECT_EQ(tree.tick(ex), Status::Failure);
  EXPECT_EQ(tree.failure_cause()->kind(), NodeKind::Action);
}

TEST(Tree, IdsAreUniqueAndFindable) {
  Tree tree(sequence(cond("A", "x"), fallback(cond("B", "x"), act("C", "x"))));
  std::set<NodeId> ids;
  tree.visit([&](const Node& n, int) {
    ids.insert(n.id());
    EXPECT_EQ(tree.find(n.id()), &n);
  });
  EXPECT_EQ(ids.size(), 5u);
  EXPECT_EQ(tree.size(), 5u);
  EXPECT_EQ(ids.count(0), 0u);
  EXPECT_EQ(tree.find(999), nullptr);
}

// Expand's use: wrap the failed condition into a Fallback. The condition keeps its id, the
// new nodes get fresh ones, untouched nodes keep theirs.
TEST(Tree, ReplaceCanWrapTheOldNodeKeepingEveryUntouchedId) {
  Tree tree(sequence(cond("On", "a"), cond("On", "b")));
  const NodeId root = tree.root().id();
  const NodeId on_a = child(tree.root(), 0).id();
  const NodeId on_b = child(tree.root(), 1).id();

  const Node& wrapped =
      tree.wrap(on_b, fallback(sequence(cond("Holding", "b"), act("Place", "b"))));
  EXPECT_EQ(tree.root().id(), root);
  EXPECT_EQ(child(tree.root(), 0).id(), on_a);
  EXPECT_EQ(&child(tree.root(), 1), &wrapped);
  EXPECT_EQ(child(wrapped, 0).id(), on_b);
  EXPECT_EQ(tree.find(on_b), &child(wrapped, 0));
  EXPECT_EQ(tree.size(), 7u);
  std::set<NodeId> ids;
  tree.visit([&](const Node& n, int) { ids.insert(n.id()); });
  EXPECT_EQ(ids.size(), 7u);
  EXPECT_GT(wrapped.id(), on_b);
}

TEST(Tree, ReplaceHaltsTheRunningSubtreeAndForgetsItsIds) {
  Tree tree(sequence(sequence(cond("Ready", "a"), act("Pick", "a"))));
  ScriptedExecutor ex;
  ex.truth["Ready(a)"] = true;
  ex.scripts["Pick(a)"] = {4, Status::Success};
  tree.tick(ex);
  const NodeId old = child(tree.root(), 0).id();
  const NodeId pick = child(child(tree.root(), 0), 1).id();
  tree.replace(old, act("Wave", "a"));
  EXPECT_EQ(ex.count("halt Pick(a)"), 1);
  EXPECT_EQ(tree.find(old), nullptr);
  EXPECT_EQ(tree.find(pick), nullptr);
  EXPECT_EQ(tree.size(), 2u);
  EXPECT_EQ(tree.tick(ex), Status::Success);
}

// What goes into the tree is built before the tree changes: a wrapper or replacement that is
// refused leaves every node, id and status as it was (the old Builder detached the node
// first, and a builder that threw lost it or left the root null).
TEST(Tree, ARefusedReplacementOrWrapLeavesTheTreeAsItWas) {
  Tree tree(sequence(cond("On", "a"), sequence(cond("Ready", "b"), act("Pick", "b"))));
  ScriptedExecutor ex;
  ex.truth["On(a)"] = true;
  ex.truth["Ready(b)"] = true;
  ex.scripts["Pick(b)"] = {4, Status::Success};
  tree.tick(ex);
  // Every node's id, kind and status, depth first.
  auto fingerprint = [&] {
    std::vector<std::tuple<NodeId, NodeKind, Status, int>> nodes;
    tree.visit(
        [&](const Node& n, int depth) { nodes.emplace_back(n.id(), n.kind(), n.status(), depth); });
    return nodes;
  };
  const auto before = fingerprint();
  const NodeId on_a = child(tree.root(), 0).id();
  const NodeId pick = child(child(tree.root(), 1), 1).id();
  auto same_as_before = [&] {
    EXPECT_EQ(fingerprint(), before);
    EXPECT_EQ(tree.size(), 5u);
    EXPECT_EQ(tree.find(on_a), &child(tree.root(), 0));
    EXPECT_EQ(ex.count("halt Pick(b)"), 0);
  };
  EXPECT_THROW(tree.replace(on_a, nullptr), std::invalid_argument);
  same_as_before();
  EXPECT_THROW(tree.wrap(on_a, act("Wave", "a")), std::invalid_argument);  // a leaf
  same_as_before();
  EXPECT_THROW(tree.wrap(pick, fallback(cond("Holding", "b")), 2), std::invalid_argument);
  same_as_before();
  EXPECT_THROW(tree.replace(999, cond("On", "e")), std::invalid_argument);
  same_as_before();
  EXPECT_EQ(tree.tick(ex), Status::Running);  // Pick(b) still runs, uninterrupted
}

TEST(Tree, ReplaceTheRoot) {
  Tree tree(cond("On", "a"));
  const NodeId on = tree.root().id();
  tree.wrap(on, std::make_unique<Sequence>());
  EXPECT_EQ(tree.root().kind(), NodeKind::Sequence);
  EXPECT_EQ(child(tree.root(), 0).id(), on);
}

// Insert's use after a conflict: a subtree placed before a running action preempts it.
TEST(Tree, InsertedSubtreeBeforeARunningActionPreemptsIt) {
  Tree tree(sequence(fallback(cond("Holding", "a"), act("Pick", "a")), act("Place", "a")));
  ScriptedExecutor ex;
  ex.truth["Holding(a)"] = true;
  ex.scripts["Place(a)"] = {5, Status::Success};
  ex.scripts["MoveAway(b)"] = {2, Status::Success};
  tree.tick(ex);
  ASSERT_EQ(ex.log.back(), "start Place(a)");
  const NodeId first = child(tree.root(), 0).id();

  tree.insert(tree.root().id(), 0, fallback(cond("Clear", "p"), act("MoveAway", "b")));
  EXPECT_EQ(child(tree.root(), 1).id(), first);
  EXPECT_EQ(tree.tick(ex), Status::Running);
  EXPECT_EQ(ex.count("halt Place(a)"), 1);
  EXPECT_EQ(ex.count("start MoveAway(b)"), 1);
}

// BTs Update retires a branch Insert put first once a later branch undid it.
TEST(Tree, RemoveHaltsTheSubtreeAndForgetsItsIds) {
  Tree tree(sequence(sequence(cond("Ready", "a"), act("Pick", "a")), cond("On", "b")));
  ScriptedExecutor ex;
  ex.truth["Ready(a)"] = true;
  ex.truth["On(b)"] = true;
  ex.scripts["Pick(a)"] = {4, Status::Success};
  tree.tick(ex);
  const NodeId branch = child(tree.root(), 0).id();
  const NodeId on_b = child(tree.root(), 1).id();
  tree.remove(branch);
  EXPECT_EQ(ex.count("halt Pick(a)"), 1);
  EXPECT_EQ(tree.find(branch), nullptr);
  EXPECT_EQ(tree.size(), 2u);
  EXPECT_EQ(child(tree.root(), 0).id(), on_b);
  EXPECT_EQ(tree.tick(ex), Status::Success);
}

TEST(Tree, MutationsRejectBadTargets) {
  Tree tree(sequence(cond("On", "a")));
  const NodeId leaf = child(tree.root(), 0).id();
  EXPECT_THROW(tree.insert(leaf, 0, cond("On", "b")), std::invalid_argument);
  EXPECT_THROW(tree.insert(999, 0, cond("On", "b")), std::invalid_argument);
  EXPECT_THROW(tree.insert(tree.root().id(), 5, cond("On", "b")), std::out_of_range);
  EXPECT_THROW(tree.replace(999, cond("On", "b")), std::invalid_argument);
  EXPECT_THROW(tree.remove(tree.root().id()), std::invalid_argument);
  EXPECT_THROW(tree.remove(999), std::invalid_argument);
  EXPECT_EQ(tree.size(), 2u);
}

TEST(Leaf, LabelAndPortLookup) {
  auto on = condition("On", {{"object", "object_1"}, {"place", "position_12"}});
  EXPECT_EQ(on->label(), "On(object_1, position_12)");
  ASSERT_NE(on->port("place"), nullptr);
  EXPECT_EQ(*on->port("place"), "position_12");
  EXPECT_EQ(on->port("nothing"), nullptr);
  EXPECT_EQ(condition("HandEmpty")->label(), "HandEmpty()");
}

TEST(Leaf, RejectsWhatBehaviorTreeCppWouldNotLoad) {
  for (const char* port : {"name", "ID", "_skipIf", "1st", "a.b", "with space", ""})
    EXPECT_THROW(condition("On", {{port, "x"}}), std::invalid_argument) << port;
  for (const char* type : {"Sequence", "ReactiveFallback", "Sleep", "1On", "On-Top", ""})
    EXPECT_THROW(action(type), std::invalid_argument) << type;
  for (const char* value : {"{key}", " {key} ", "=", "line\nbreak"})
    EXPECT_THROW(condition("On", {{"object", value}}), std::invalid_argument) << value;
  EXPECT_THROW(condition("On", {{"object", "a"}, {"object", "b"}}), std::invalid_argument);
  EXPECT_NO_THROW(condition("On", {{"object", "{"}, {"place", "a=b & <c>"}}));
}

}  // namespace
}  // namespace llmbt::bt
