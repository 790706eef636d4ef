// BTs Update: the paper's Figures 7-9 as exact tree shapes, and whole runs on a symbolic world
// (disturbances, unachievable conditions, conflicting goals, bounds, the trace).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "fact_world.hpp"
#include "llmbt/atl/atl.hpp"
#include "llmbt/update/update_loop.hpp"

namespace llmbt::update {
namespace {

const atl::Library& cargo_atl() {
  static const atl::Library library =
      atl::load_library(std::string(LLMBT_DATA) + "/atl/fixed_manipulator.yaml");
  return library;
}

// `→(?(On(a, p) …) …)`: the structure of a subtree in one line, actions in brackets.
std::string shape(const bt::Node& node) {
  switch (node.kind()) {
    case bt::NodeKind::Condition:
      return static_cast<const bt::Leaf&>(node).label();
    case bt::NodeKind::Action:
      return "[" + static_cast<const bt::Leaf&>(node).label() + "]";
    default:
      break;
  }
  std::string out = node.kind() == bt::NodeKind::Sequence ? "→(" : "?(";
  for (std::size_t i = 0; i < node.children().size(); ++i)
    out += (i ? " " : "") + shape(*node.children()[i]);
  return out + ")";
}

atl::Atom atom(const std::string& text) { return atl::parse_atom(text, "test", 0); }

// Robot holds a; b stands on p; q and r are free: the paper's hard case.
test::FactWorld hard_case_world() {
  test::FactWorld w;
  w.slots = {"p", "q", "r"};
  w.on = {{"a", ""}, {"b", "p"}};
  w.held = "a";
  return w;
}

atl::WorldView view_of(const test::FactWorld& w, const map::SemanticMap& m,
                       const std::set<std::string>& avoid) {
  atl::WorldView v{m, [&w](const atl::Atom& a) { return w.holds(a); }, {}, {}, {}, {}};
  for (const auto& id : avoid) v.penalty[id] = 1;
  return v;
}

class Ticker : public bt::LeafExecutor {
 public:
  explicit Ticker(world::World& w) : w_(w) {}
  bool check(const bt::Condition& c) override { return w_.holds(atom_of(c)); }
  bt::Status start(const bt::Action& a) override { return w_.start(atom_of(a)); }
  bt::Status resume(const bt::Action& a) override { return w_.resume(atom_of(a)); }
  void halt(const bt::Action& a) override { w_.halt(atom_of(a)); }

 private:
  world::World& w_;
};

// Fig. 7: Expand builds Fallback(c_f, Sequence(Pre(a), a)) for every a with c_f in Post(a).
TEST(Expand, BuildsAFallbackOfTheConditionAndEveryAchievingAction) {
  test::FactWorld w = hard_case_world();
  const auto m = w.observe();
  const Expansion e = expand(cargo_atl(), atom("On(a, q)"), view_of(w, m, {}));
  ASSERT_EQ(e.actions.size(), 1u);
  EXPECT_EQ(e.actions[0].action.text(), "Place(a, q)");
  auto alternatives = e.alternatives(cargo_atl());
  ASSERT_EQ(alternatives.size(), 1u);
  EXPECT_EQ(shape(*alternatives[0]), "→(Holding(a) Open(q) Clear(q) [Place(a, q)])");
}

TEST(Expand, ListsAllCandidatesCheapestFirstAndBindsFreeParametersFromTheWorld) {
  test::FactWorld w = hard_case_world();
  w.held.clear();
  w.on["a"] = "q";
  const auto m = w.observe();
  // HandEmpty holds here, but Expand lists its achievers all the same: Place cannot ground
  // (nothing chooses its place), PutDown can, with the held object and a free place.
  w.held = "a";
  w.on["a"] = "";
  const Expansion e = expand(cargo_atl(), atom("HandEmpty()"), view_of(w, w.observe(), {"q"}));
  ASSERT_EQ(e.actions.size(), 1u);
  EXPECT_EQ(e.actions[0].action.text(), "PutDown(a, r)");  // q is a goal's place: avoided
  ASSERT_EQ(e.rejected.size(), 1u);
  EXPECT_NE(e.rejected[0].find("Place"), std::string::npos);
  (void)m;
}

TEST(Expand, BindsTheObstacleThatStandsOnThePlace) {
  test::FactWorld w = hard_case_world();
  const auto m = w.observe();
  const Expansion e = expand(cargo_atl(), atom("Clear(p)"), view_of(w, m, {"p"}));
  ASSERT_EQ(e.actions.size(), 1u);
  EXPECT_EQ(e.actions[0].action.text(), "MoveAway(b, p, q)");
  EXPECT_EQ(e.actions[0].pre.size(), 3u);  // HandEmpty, Open(b), Reachable(b)
}

TEST(Expand, ReportsWhyNothingAchievesACondition) {
  test::FactWorld w = hard_case_world();
  const auto m = w.observe();
  EXPECT_TRUE(expand(cargo_atl(), atom("Blocks(a, b)"), view_of(w, m, {})).actions.empty());
  const Expansion gone = expand(cargo_atl(), atom("On(z, q)"), view_of(w, m, {}));
  EXPECT_TRUE(gone.actions.empty());
  ASSERT_FALSE(gone.rejected.empty());
  EXPECT_NE(gone.rejected[0].find("z is not in the world"), std::string::npos);
}

// Insert without conflict: c_f is replaced by the expanded subtree and keeps its identity.
TEST(Insert, WithoutConflictReplacesTheFailedCondition) {
  test::FactWorld w = hard_case_world();
  w.on["b"] = "r";
  bt::Tree tree = initial_tree(cargo_atl(), {atom("On(a, p)")});
  Ticker ticker(w);
  ASSERT_EQ(tree.tick(ticker), bt::Status::Failure);
  const bt::NodeId on = tree.root().children()[0]->id();
  const auto failed = failed_leaves(tree);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0]->id(), on);
  const auto m = w.observe();
  const Insertion ins =
      insert(tree, cargo_atl(), on, expand(cargo_atl(), atom("On(a, p)"), view_of(w, m, {})));
  EXPECT_EQ(ins.mode, Insertion::Mode::Replaced);
  EXPECT_EQ(shape(tree.root()), "→(?(On(a, p) →(Holding(a) Open(p) Clear(p) [Place(a, p)])))");
  EXPECT_EQ(tree.root().children()[0]->children()[0]->id(), on);
}

// GetFailedNode passes over the condition an expansion expands (it has been expanded already),
// not over the first child of a Fallback a user wrote in the same shape.
TEST(FailedLeaves, AHandWrittenFallbackIsNoExpansion) {
  test::FactWorld w = hard_case_world();
  Ticker ticker(w);
  auto children = [] {
    return std::make_pair(bt::condition("On", {{"object", "a"}, {"place", "p"}}),
                          bt::condition("Holding", {{"object", "b"}}));
  };
  auto [on, holding] = children();
  bt::Tree plain(bt::sequence(bt::fallback(std::move(on), std::move(holding))));
  auto expansion = std::make_unique<bt::Fallback>(bt::Fallback::Role::Expansion);
  auto [on2, holding2] = children();
  expansion->add(std::move(on2));
  expansion->add(std::move(holding2));
  bt::Tree expanded(bt::sequence(std::move(expansion)));
  ASSERT_EQ(plain.tick(ticker), bt::Status::Failure);
  ASSERT_EQ(expanded.tick(ticker), bt::Status::Failure);
  auto labels = [](const bt::Tree& t) {
    std::string out;
    for (const bt::Leaf* leaf : failed_leaves(t)) out += leaf->label() + ";";
    return out;
  };
  EXPECT_EQ(labels(plain), "On(a, p);Holding(b);");
  EXPECT_EQ(labels(expanded), "Holding(b);");
}

// Figs. 8-9 and DESIGN.md's worked example: Clear(p)'s achiever needs HandEmpty, of type
// hand like the higher-priority Holding(a) that holds; replacing Clear(p) in place would
// deadlock, so the expansion goes before Holding(a) and Clear(p) stays where it was.
TEST(Insert, WithConflictGoesBeforeTheConflictingCondition) {
  test::FactWorld w = hard_case_world();
  bt::Tree tree = initial_tree(cargo_atl(), {atom("On(a, p)")});
  Ticker ticker(w);
  tree.tick(ticker);
  auto m = w.observe();
  insert(tree, cargo_atl(), tree.root().children()[0]->id(),
         expand(cargo_atl(), atom("On(a, p)"), view_of(w, m, {"a", "p"})));
  ASSERT_EQ(tree.tick(ticker), bt::Status::Failure);
  const auto failed = failed_leaves(tree);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_EQ(failed[0]->label(), "Clear(p)");
  const bt::NodeId clear = failed[0]->id();

  m = w.observe();
  const Insertion ins = insert(tree, cargo_atl(), clear,
                               expand(cargo_atl(), atom("Clear(p)"), view_of(w, m, {"a", "p"})));
  EXPECT_EQ(ins.mode, Insertion::Mode::InsertedBefore);
  // Holding(a) shares the hand with HandEmpty(), Open(p) the doors with Open(b): the expansion
  // goes before the first of them.
  ASSERT_EQ(ins.conflicts.size(), 2u);
  EXPECT_EQ(static_cast<const bt::Leaf*>(tree.find(ins.conflicts[0]))->label(), "Holding(a)");
  EXPECT_EQ(static_cast<const bt::Leaf*>(tree.find(ins.conflicts[1]))->label(), "Open(p)");
  EXPECT_EQ(shape(tree.root()),
            "→(?(On(a, p) →(?(Clear(p) →(HandEmpty() Open(b) Reachable(b) [MoveAway(b, p, q)])) "
            "Holding(a) Open(p) Clear(p) [Place(a, p)])))");
  EXPECT_NE(tree.find(clear), nullptr);  // the original stays, with its id
}

Result run_task(test::FactWorld& w, const std::vector<std::string>& goals, Bounds bounds = {},
                std::ostream* trace_out = nullptr) {
  std::vector<atl::Atom> atoms;
  for (const auto& g : goals) atoms.push_back(atom(g));
  bt::Tree tree = initial_tree(cargo_atl(), atoms);
  Trace trace(trace_out);
  return run(tree, w, Task{cargo_atl(), atoms}, bounds, &trace);
}

// Goals about the robot (`robot: true` in the ATL: Holding, HandEmpty, Near) come last, the
// others keep their order; the loop still names each goal by its place in the task.
TEST(InitialTree, PutsTheGoalsAboutTheRobotLast) {
  const bt::Tree tree = initial_tree(
      cargo_atl(), {atom("Holding(a)"), atom("On(b, p)"), atom("HandEmpty()"), atom("Clear(q)")});
  EXPECT_EQ(shape(tree.root()), "→(On(b, p) Clear(q) Holding(a) HandEmpty())");
}

// The paper's hard case, end to end: set a down, move b away, pick a again, place it.
TEST(Run, HardCaseSetsDownMovesTheObstaclePicksAgainAndPlaces) {
  test::FactWorld w = hard_case_world();
  const Result r = run_task(w, {"On(a, p)"});
  EXPECT_EQ(r.verdict, Verdict::Success) << r.reason;
  // MoveAway was grounded with q; PutDown, which makes its hand free, leaves q to it (Clear(q)
  // is a where term of the action it serves) and takes r, so no action went stale.
  EXPECT_EQ(w.done, (std::vector<std::string>{"PutDown(a, r)", "MoveAway(b, p, q)", "Pick(a)",
                                              "Place(a, p)"}));
  EXPECT_EQ(r.expansions, 4);
}

// An observer gets each change of the tree as pieces: for an expansion the failed condition's
// node (in the tree after the change, still that condition), the expansion and the insertion.
TEST(Run, TheObserverReceivesEachUpdateAsPieces) {
  struct Updates : Observer {
    std::vector<std::string> lines;
    void on_update(std::uint64_t, const bt::Tree& tree, const TreeUpdate& u) override {
      lines.push_back(describe(u, tree));
      if (u.kind != TreeUpdate::Kind::Expanded) return;
      ASSERT_NE(u.expansion, nullptr);
      ASSERT_NE(u.insertion, nullptr);
      const bt::Node* failed = tree.find(u.failed);
      ASSERT_NE(failed, nullptr);
      ASSERT_EQ(failed->kind(), bt::NodeKind::Condition);
      EXPECT_EQ(static_cast<const bt::Leaf*>(failed)->label(), u.expansion->condition.text());
      EXPECT_NE(tree.find(u.insertion->subtree), nullptr);
    }
  } updates;
  test::FactWorld w = hard_case_world();
  const std::vector<atl::Atom> goals{atom("On(a, p)")};
  bt::Tree tree = initial_tree(cargo_atl(), goals);
  const Result r = run(tree, w, Task{cargo_atl(), goals}, {}, nullptr, &updates);
  EXPECT_EQ(r.verdict, Verdict::Success) << r.reason;
  ASSERT_EQ(updates.lines.size(), 4u);
  EXPECT_EQ(updates.lines[0], "On(a, p) ← Place(a, p), replaced");
  EXPECT_NE(updates.lines[1].find(", inserted before Holding(a)"), std::string::npos)
      << updates.lines[1];
}

TEST(Run, RecoversFromADropWhileCarrying) {
  test::FactWorld w;
  w.slots = {"s", "p", "t"};
  w.on = {{"a", "s"}};
  w.disturb = [&w](std::uint64_t) -> std::vector<world::WorldEvent> {
    if (w.held != "a" || w.done.size() != 1) return {};
    w.held.clear();
    w.on["a"] = "t";
    return {{"drop", "a dropped onto t"}};
  };
  const Result r = run_task(w, {"On(a, p)"});
  EXPECT_EQ(r.verdict, Verdict::Success) << r.reason;
  EXPECT_EQ(w.done, (std::vector<std::string>{"Pick(a)", "Pick(a)", "Place(a, p)"}));
}

TEST(Run, UnblocksACoveredObjectBeforePickingIt) {
  test::FactWorld w;
  w.slots = {"s", "p", "t"};
  w.on = {{"a", "s"}, {"c", "s"}};
  w.blockers["a"] = {"c"};
  const Result r = run_task(w, {"On(a, p)"});
  EXPECT_EQ(r.verdict, Verdict::Success) << r.reason;
  EXPECT_EQ(w.done, (std::vector<std::string>{"Unblock(c, a, t)", "Pick(a)", "Place(a, p)"}));
}

TEST(Run, ConditionNoActionAchievesEndsTheTaskNamingIt) {
  test::FactWorld w = hard_case_world();
  const Result r = run_task(w, {"Blocks(a, b)"});
  EXPECT_EQ(r.verdict, Verdict::Unachievable);
  EXPECT_EQ(r.reason, "unachievable: Blocks(a, b) (no action achieves it)");
  EXPECT_EQ(r.ticks, 3u);  // the first way and the two tries again, a tick each
}

TEST(Run, AnObjectMissingFromTheWorldIsUnachievable) {
  test::FactWorld w = hard_case_world();
  const Result r = run_task(w, {"On(z, q)"});
  EXPECT_EQ(r.verdict, Verdict::Unachievable);
  EXPECT_NE(r.reason.find("On(z, q)"), std::string::npos);
  EXPECT_NE(r.reason.find("z is not in the world"), std::string::npos);
}

TEST(Run, GoalsThatUndoEachOtherEndInAFailureNamingThem) {
  test::FactWorld w;
  w.slots = {"s", "t", "u"};
  w.on = {{"a", "s"}, {"b", "t"}};
  std::ostringstream trace;
  const Result r = run_task(w, {"Holding(a)", "Holding(b)"}, {}, &trace);
  EXPECT_EQ(r.verdict, Verdict::ConflictingGoals) << r.reason;
  EXPECT_NE(r.reason.find("Holding(a)"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("Holding(b)"), std::string::npos) << r.reason;
  EXPECT_LT(r.ticks, 300u);
  // Before the verdict the run tried twice more, the second time in the reverse order.
  std::vector<nlohmann::json> retries;
  std::istringstream lines(trace.str());
  for (std::string line; std::getline(lines, line);)
    if (auto j = nlohmann::json::parse(line); j["event"] == "retry") retries.push_back(j);
  ASSERT_EQ(retries.size(), 2u) << trace.str();
  EXPECT_EQ(retries[0]["verdict"], "conflicting_goals");
  EXPECT_EQ(retries[0]["order"], nlohmann::json::array({"Holding(a)", "Holding(b)"}));
  EXPECT_EQ(retries[1]["order"], nlohmann::json::array({"Holding(b)", "Holding(a)"}));
}

// b set down on q stands in front of a on y. a is placed first, and b's branch goes before
// a's (Insert's conflict rule); then a person moves a to y. Placing b blocks a and unblocking
// a undoes b's goal, over and over in the paper's loop; here both goals come to hold.
TEST(Run, GoalsInAnOrderThatMakesThemFightAreReordered) {
  test::FactWorld w;
  w.slots = {"s", "y", "p", "q", "t"};
  w.on = {{"a", "s"}, {"b", "t"}};
  w.shadows["q"] = {"y"};
  w.disturb = [&w, moved = false](std::uint64_t) mutable -> std::vector<world::WorldEvent> {
    if (moved || w.on["a"] != "p") return {};
    moved = true;
    w.on["a"] = "y";
    return {{"move", "a moved to y"}};
  };
  std::ostringstream trace;
  const Result r = run_task(w, {"On(a, p)", "On(b, q)"}, {}, &trace);
  EXPECT_EQ(r.verdict, Verdict::Success) << r.reason << trace.str();
  EXPECT_TRUE(w.holds(atom("On(a, p)")) && w.holds(atom("On(b, q)")));
  EXPECT_NE(trace.str().find(R"("event":"reorder")"), std::string::npos) << trace.str();
  EXPECT_LT(r.ticks, 200u);
}

// a on s4 is behind s1 and s2, and c on s2 blocks it. The one spot out of a's way is s3,
// where b stands; b can only go to s1, in front of a again. Every way to make a reachable
// leads back to a world seen before: the run ends naming the condition, long before the
// no-progress bound.
TEST(Run, AConditionMetAgainInTheSameWorldEndsUnachievable) {
  test::FactWorld w;
  w.slots = {"s1", "s2", "s3", "s4"};
  w.on = {{"a", "s4"}, {"b", "s3"}, {"c", "s2"}};
  w.shadows = {{"s1", {"s4"}}, {"s2", {"s4"}}};
  std::ostringstream trace;
  const Result r = run_task(w, {"Holding(a)"}, {}, &trace);
  EXPECT_EQ(r.verdict, Verdict::Unachievable) << r.reason << trace.str();
  EXPECT_EQ(r.reason.rfind("unachievable: Reachable(a) (every way to achieve it led back", 0), 0u)
      << r.reason;
  EXPECT_LT(r.ticks, 100u);
}

// A goal that holds at the start and is undone by an earlier goal's actions is not a
// conflict: the tree reaches it later (`On(a, p); HandEmpty()` picks a up, then sets it down).
TEST(Run, ALaterGoalUndoneOnTheWayIsNoConflict) {
  test::FactWorld w;
  w.slots = {"s", "p", "t", "u"};
  w.on = {{"a", "s"}, {"b", "t"}};
  const Result r = run_task(w, {"On(a, p)", "On(b, u)", "HandEmpty()"});
  EXPECT_EQ(r.verdict, Verdict::Success) << r.reason;
}

TEST(Run, AFailedActionIsGroundedAgain) {
  test::FactWorld w;
  w.slots = {"s", "p"};
  w.on = {{"a", "s"}};
  w.fail_once = {"Pick(a)"};
  const Result r = run_task(w, {"On(a, p)"});
  EXPECT_EQ(r.verdict, Verdict::Success) << r.reason;
  EXPECT_EQ(w.done, (std::vector<std::string>{"Pick(a)", "Place(a, p)"}));
}

// MoveAway was grounded for b; before it starts, b is gone from p and c stands there: its
// `where` no longer holds, so it is grounded again instead of moving b for nothing.
TEST(Run, AnActionWhoseWhereNoLongerHoldsIsGroundedAgain) {
  test::FactWorld w;
  w.slots = {"p", "q", "r"};
  w.on = {{"b", "p"}};
  w.disturb = [&w](std::uint64_t tick) -> std::vector<world::WorldEvent> {
    if (tick != 2) return {};
    w.on["b"] = "r";
    w.on["c"] = "p";
    return {{"move", "b moved to r, c put on p"}};
  };
  std::ostringstream trace;
  const Result r = run_task(w, {"Clear(p)"}, {}, &trace);
  EXPECT_EQ(r.verdict, Verdict::Success) << r.reason;
  EXPECT_EQ(w.done, (std::vector<std::string>{"MoveAway(c, p, q)"}));
  EXPECT_NE(trace.str().find("where On(b, p) no longer holds"), std::string::npos);
}

// A world that names the action in its reason, as the simulator does: the reason says it once.
TEST(Run, AFailureReasonNamesTheActionOnce) {
  struct NamingWorld : test::FactWorld {
    std::string failure_reason() const override {
      return "Pick(a): " + test::FactWorld::failure_reason();
    }
  } w;
  w.slots = {"s"};
  w.on = {{"a", "s"}};
  w.fail_once = {"Pick(a)"};
  Bounds bounds;
  bounds.max_ticks = 3;
  const Result r = run_task(w, {"Holding(a)"}, bounds);
  EXPECT_EQ(r.reason, "tick limit (3) reached; last failure: Pick(a): scripted failure");
}

TEST(Run, EveryBoundEndsTheRunWithItsReason) {
  test::FactWorld w = hard_case_world();
  Bounds few_ticks;
  few_ticks.max_ticks = 3;
  Result r = run_task(w, {"On(a, p)"}, few_ticks);
  EXPECT_EQ(r.verdict, Verdict::TickLimit);
  EXPECT_EQ(r.ticks, 3u);
  EXPECT_NE(r.reason.find("tick limit (3)"), std::string::npos);

  test::FactWorld w2 = hard_case_world();
  Bounds one_expansion;
  one_expansion.max_expansions = 1;
  r = run_task(w2, {"On(a, p)"}, one_expansion);
  EXPECT_EQ(r.verdict, Verdict::ExpansionLimit);
  EXPECT_EQ(r.expansions, 1);
}

// A sensor that flickers: CanFull() changes every tick, so Water and Refill keep preempting
// each other and neither finishes. The run ends with no_progress, naming the action.
TEST(Run, BranchesThatKeepPreemptingEachOtherEndWithNoProgress) {
  class FlickeringGarden : public world::World {
   public:
    bool holds(const atl::Atom& c) const override {
      if (c.name == "CanFull") return tick_ % 2 == 0;
      if (c.name == "Near") return true;
      if (c.name == "Watered") return false;
      throw std::invalid_argument(c.name);
    }
    bt::Status start(const atl::Atom&) override { return bt::Status::Running; }
    bt::Status resume(const atl::Atom&) override { return bt::Status::Running; }
    void halt(const atl::Atom&) override {}
    std::vector<world::WorldEvent> advance(std::uint64_t tick) override {
      tick_ = tick;
      return {};
    }
    map::SemanticMap observe() const override {
      map::SemanticMap m;
      m.robot.id = "robot";
      map::Object fern;
      fern.id = fern.name = "fern";
      fern.color = "green";
      fern.shape = "pot";
      m.objects.push_back(fern);
      return m;
    }

   private:
    std::uint64_t tick_ = 0;
  } garden;
  const atl::Library toy = atl::load_library(std::string(LLMBT_DATA) + "/examples/toy_robot.yaml");
  const std::vector<atl::Atom> goals{atom("Watered(fern)")};
  bt::Tree tree = initial_tree(toy, goals);
  const Result r = run(tree, garden, Task{toy, goals}, Bounds{});
  EXPECT_EQ(r.verdict, Verdict::NoProgress) << r.reason;
  EXPECT_NE(r.reason.find("started 10 times"), std::string::npos) << r.reason;
  EXPECT_LT(r.ticks, 100u);
}

// Never an empty Fallback: every Fallback holds its condition and at least one alternative.
TEST(Run, NoFallbackIsEverEmpty) {
  struct Check : Observer {
    int updates = 0;
    void on_update(std::uint64_t, const bt::Tree& tree, const TreeUpdate&) override {
      ++updates;
      tree.visit([](const bt::Node& n, int) {
        if (n.kind() == bt::NodeKind::Fallback) {
          EXPECT_GE(n.children().size(), 2u);
        }
      });
    }
  } check;
  test::FactWorld w = hard_case_world();
  std::vector<atl::Atom> goals{atom("On(a, p)"), atom("On(b, q)")};
  bt::Tree tree = initial_tree(cargo_atl(), goals);
  const Result r = run(tree, w, Task{cargo_atl(), goals}, {}, nullptr, &check);
  EXPECT_EQ(r.verdict, Verdict::Success) << r.reason;
  EXPECT_GT(check.updates, 3);
}

TEST(Trace, EveryLineIsJsonAndTheRunIsThere) {
  test::FactWorld w = hard_case_world();
  std::ostringstream out;
  run_task(w, {"On(a, p)"}, {}, &out);
  std::istringstream lines(out.str());
  std::map<std::string, int> events;
  std::string line;
  nlohmann::json last;
  while (std::getline(lines, line)) {
    last = nlohmann::json::parse(line);
    ASSERT_TRUE(last.contains("tick"));
    ++events[last["event"].get<std::string>()];
  }
  for (const char* e : {"tick", "start", "finish", "expansion", "insertion", "conflict", "verdict"})
    EXPECT_GT(events[e], 0) << e;
  EXPECT_EQ(events["verdict"], 1);
  EXPECT_EQ(last["event"], "verdict");
  EXPECT_EQ(last["status"], "success");
  EXPECT_EQ(last["expansions"], 4);
}

// A perceiving world's note of what it came to believe is traced as `perception`, not as a
// disturbance of the world.
TEST(Trace, APerceptionNoteIsNotADisturbance) {
  test::FactWorld w = hard_case_world();
  w.disturb = [](std::uint64_t tick) -> std::vector<world::WorldEvent> {
    if (tick != 2) return {};
    world::WorldEvent note{"missing", "c is not where the robot believed it", "c"};
    note.disturbance = false;
    return {note};
  };
  std::ostringstream out;
  const Result r = run_task(w, {"On(a, p)"}, {}, &out);
  EXPECT_EQ(r.verdict, Verdict::Success) << r.reason;
  EXPECT_NE(out.str().find(R"({"tick":2,"event":"perception","kind":"missing","text":"c is not)"),
            std::string::npos)
      << out.str();
  EXPECT_EQ(out.str().find(R"("event":"disturbance")"), std::string::npos);
}

}  // namespace
}  // namespace llmbt::update
