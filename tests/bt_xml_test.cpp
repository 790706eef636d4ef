// BehaviorTree.CPP v4 XML: exact round trip, the loading rules of BehaviorTree.CPP 4.x and
// Groot2, and a clear error with the line for every malformed file.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cctype>
#include <functional>
#include <map>
#include <set>

#include "llmbt/bt/render.hpp"
#include "llmbt/bt/xml.hpp"
#include "llmbt/error.hpp"

namespace llmbt::bt {
namespace {

// The DESIGN.md worked example after the conflict insertion, with a name on one control.
std::unique_ptr<Node> paper_hard_case() {
  auto on = [](const char* o, const char* p) {
    return condition("On", {{"object", o}, {"place", p}});
  };
  auto goal = fallback(
      on("a", "P"),
      sequence(fallback(condition("Clear", {{"place", "P"}}),
                        sequence(condition("HandEmpty"),
                                 action("MoveAway", {{"object", "b"}, {"place", "P"}}))),
               fallback(condition("Holding", {{"object", "a"}}),
                        sequence(condition("HandEmpty"), action("Pick", {{"object", "a"}}))),
               condition("Clear", {{"place", "P"}}),
               action("Place", {{"object", "a"}, {"place", "P"}})));
  goal->set_name("goal 1");
  return sequence(std::move(goal));
}

std::string text_with_ids(const Tree& tree) {
  RenderOptions options;
  options.show_ids = true;
  return to_text(tree, options);
}

TEST(Xml, RoundTripIsExact) {
  Tree tree(paper_hard_case());
  const std::string xml = write_xml(tree, "HardCase");
  LoadedTree loaded = parse_xml(xml, "mem.xml");
  EXPECT_EQ(loaded.tree_id, "HardCase");
  EXPECT_EQ(write_xml(loaded.tree, loaded.tree_id), xml);
  EXPECT_EQ(text_with_ids(loaded.tree), text_with_ids(tree));
  EXPECT_EQ(loaded.tree.root().children()[0]->name(), "goal 1");
}

// Independent of our reader: check the written file against what BehaviorTree.CPP 4.x's
// loader (VerifyXML, createNodeFromXML) and Groot2 require.
TEST(Xml, WrittenFileFollowsBehaviorTreeCppRules) {
  Tree tree(paper_hard_case());
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(write_xml(tree).c_str()), tinyxml2::XML_SUCCESS);
  const auto* root = doc.RootElement();
  EXPECT_STREQ(root->Name(), "root");
  EXPECT_STREQ(root->Attribute("BTCPP_format"), "4");
  EXPECT_STREQ(root->Attribute("main_tree_to_execute"), "MainTree");
  const auto* bt = root->FirstChildElement("BehaviorTree");
  ASSERT_NE(bt, nullptr);
  EXPECT_STREQ(bt->Attribute("ID"), "MainTree");  // needed: root has two children
  ASSERT_NE(bt->FirstChildElement(), nullptr);
  EXPECT_EQ(bt->FirstChildElement()->NextSiblingElement(), nullptr);

  std::map<std::string, std::set<std::string>> used;  // leaf type -> attributes used
  std::function<void(const tinyxml2::XMLElement*)> walk = [&](const tinyxml2::XMLElement* e) {
    const std::string tag = e->Name();
    EXPECT_NE(tag, "Action");  // compact form only
    EXPECT_NE(tag, "Condition");
    EXPECT_NE(tag, "Sequence");
    EXPECT_NE(tag, "Fallback");
    if (tag == "ReactiveSequence" || tag == "ReactiveFallback") {
      EXPECT_NE(e->FirstChildElement(), nullptr) << "a control needs a child";
    } else {
      EXPECT_EQ(e->FirstChildElement(), nullptr) << "a leaf has no child";
      auto& ports = used[tag];
      for (auto* a = e->FirstAttribute(); a; a = a->Next()) ports.insert(a->Name());
    }
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) walk(c);
  };
  walk(bt->FirstChildElement());

  std::map<std::string, std::set<std::string>> declared;
  std::map<std::string, std::string> kind;
  const auto* model = root->FirstChildElement("TreeNodesModel");
  ASSERT_NE(model, nullptr);
  for (auto* m = model->FirstChildElement(); m; m = m->NextSiblingElement()) {
    kind[m->Attribute("ID")] = m->Name();
    auto& ports = declared[m->Attribute("ID")];
    for (auto* p = m->FirstChildElement(); p; p = p->NextSiblingElement()) {
      EXPECT_STREQ(p->Name(), "input_port");
      ports.insert(p->Attribute("name"));
    }
  }
  EXPECT_EQ(declared, used);  // every leaf declared, with exactly the ports its instances use
  EXPECT_EQ(kind["Pick"], "Action");
  EXPECT_EQ(kind["MoveAway"], "Action");
  EXPECT_EQ(kind["On"], "Condition");
  EXPECT_EQ(kind["HandEmpty"], "Condition");
}

TEST(Xml, EscapesSpecialCharacters) {
  Tree tree(sequence(condition("Says", {{"text", "a < b & \"c\" 'd' > e — ü"}})));
  const std::string xml = write_xml(tree);
  EXPECT_NE(xml.find("&lt;"), std::string::npos);
  EXPECT_NE(xml.find("&amp;"), std::string::npos);
  EXPECT_NE(xml.find("&quot;"), std::string::npos);
  LoadedTree loaded = parse_xml(xml, "mem.xml");
  const auto& leaf = static_cast<const Leaf&>(*loaded.tree.root().children()[0]);
  EXPECT_EQ(*leaf.port("text"), "a < b & \"c\" 'd' > e — ü");
  EXPECT_EQ(write_xml(loaded.tree), xml);
}

TEST(Xml, ModelDeclaresTheUnionOfPortsAcrossInstances) {
  Tree tree(
      sequence(action("Go", {{"to", "desk"}}), action("Go", {{"to", "bar"}, {"via", "door"}})));
  LoadedTree loaded = parse_xml(write_xml(tree), "mem.xml");
  EXPECT_EQ(loaded.tree.size(), 3u);
  EXPECT_NE(write_xml(tree).find("<input_port name=\"via\"/>"), std::string::npos);
}

TEST(Xml, ReadsCommentsAndNamesAndKeepsPortOrder) {
  const char* xml = R"(<?xml version="1.0"?>
<!-- written by hand -->
<root BTCPP_format="4">
  <BehaviorTree ID="T">
    <ReactiveFallback name="deliver">
      <On place="desk" object="milk"/>
      <Bring object="milk" name="bring it"/>
    </ReactiveFallback>
  </BehaviorTree>
  <TreeNodesModel>
    <Condition ID="On"><input_port name="object"/><input_port name="place"/></Condition>
    <Action ID="Bring" editable="true"><input_port name="object"/></Action>
  </TreeNodesModel>
</root>)";
  LoadedTree loaded = parse_xml(xml, "hand.xml");
  EXPECT_EQ(loaded.tree.root().name(), "deliver");
  const auto& on = static_cast<const Leaf&>(*loaded.tree.root().children()[0]);
  EXPECT_EQ(on.label(), "On(desk, milk)");  // attribute order is port order
  EXPECT_EQ(loaded.tree.root().children()[1]->name(), "bring it");
  EXPECT_EQ(loaded.tree.root().children()[1]->kind(), NodeKind::Action);
}

// BTs Update marks the Fallbacks it builds; the XML keeps the mark, and a hand-written Fallback
// of the same shape stays a plain one.
TEST(Xml, KeepsTheMarkOfAnExpansion) {
  auto expansion = std::make_unique<Fallback>(Fallback::Role::Expansion);
  expansion->add(condition("Holding", {{"object", "a"}}));
  expansion->add(action("Pick", {{"object", "a"}}));
  Tree tree(sequence(std::move(expansion), fallback(condition("Holding", {{"object", "b"}}),
                                                    action("Pick", {{"object", "b"}}))));
  const std::string xml = write_xml(tree);
  EXPECT_NE(xml.find("<ReactiveFallback _expansion=\"true\">"), std::string::npos) << xml;
  EXPECT_EQ(xml.find("_expansion=\"false\""), std::string::npos) << xml;
  const LoadedTree loaded = parse_xml(xml, "mem.xml");
  EXPECT_NE(expanded_condition(*loaded.tree.root().children()[0]), nullptr);
  EXPECT_EQ(expanded_condition(*loaded.tree.root().children()[1]), nullptr);
  EXPECT_EQ(write_xml(loaded.tree), xml);
}

struct Malformed {
  const char* what;
  std::string xml;
  int line;
  const char* reason;  // a part of the one-line reason
};

std::string wrap(const std::string& tree, const std::string& model) {
  return "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"T\">\n" + tree +
         "\n</BehaviorTree>\n<TreeNodesModel>\n" + model + "\n</TreeNodesModel>\n</root>\n";
}
const std::string kModel = "<Condition ID=\"On\"><input_port name=\"object\"/></Condition>";

class XmlRejects : public ::testing::TestWithParam<Malformed> {};

TEST_P(XmlRejects, WithOneLineAndTheLineNumber) {
  const Malformed& m = GetParam();
  try {
    parse_xml(m.xml, "bad.xml");
    FAIL() << m.what << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "bad.xml");
    EXPECT_EQ(e.line(), m.line) << m.what << ": " << e.what();
    EXPECT_NE(e.reason().find(m.reason), std::string::npos) << m.what << ": " << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

std::string deep(int levels) {
  std::string open, close;
  for (int i = 0; i < levels; ++i) open += "<ReactiveSequence>", close += "</ReactiveSequence>";
  return open + "<On object=\"a\"/>" + close;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, XmlRejects,
    ::testing::Values(
        Malformed{"not xml", "<root BTCPP_format=\"4\">\n<BehaviorTree>\n</root>", 2, "not closed"},
        Malformed{"empty", "", 1, "empty"}, Malformed{"wrong root", "<tree/>", 1, "must be <root>"},
        Malformed{"no format", "<root>\n</root>", 1, "BTCPP_format=\"4\""},
        Malformed{"format 3", "<root BTCPP_format=\"3\"/>", 1, "BTCPP_format=\"4\""},
        Malformed{"no tree", "<root BTCPP_format=\"4\"/>", 1, "no <BehaviorTree>"},
        Malformed{"unknown under root",
                  "<root BTCPP_format=\"4\">\n<include path=\"x.xml\"/>\n</root>", 2,
                  "not supported"},
        Malformed{"tree without ID",
                  "<root BTCPP_format=\"4\">\n<BehaviorTree>\n<On/>\n</BehaviorTree>\n</root>", 2,
                  "needs an ID"},
        Malformed{"main tree mismatch",
                  "<root BTCPP_format=\"4\" main_tree_to_execute=\"X\">\n<BehaviorTree "
                  "ID=\"T\"><On/></BehaviorTree></root>",
                  1, "names no tree"},
        Malformed{"two nodes in tree", wrap("<On object=\"a\"/>\n<On object=\"b\"/>", kModel), 2,
                  "exactly one node"},
        Malformed{"empty tree", wrap("", kModel), 2, "exactly one node"},
        Malformed{"non-reactive", wrap("<Sequence>\n<On object=\"a\"/></Sequence>", kModel), 3,
                  "not reactive"},
        Malformed{"explicit form",
                  wrap("<ReactiveSequence>\n<Condition ID=\"On\" object=\"a\"/></ReactiveSequence>",
                       kModel),
                  4, "compact form"},
        Malformed{"undeclared node",
                  wrap("<ReactiveSequence>\n<Pick object=\"a\"/></ReactiveSequence>", kModel), 4,
                  "'Pick' is not declared"},
        Malformed{
            "undeclared port",
            wrap("<ReactiveSequence>\n<On object=\"a\" place=\"p\"/>\n</ReactiveSequence>", kModel),
            4, "port 'place' of On is not declared"},
        Malformed{"leaf with child", wrap("<On object=\"a\">\n<On object=\"b\"/></On>", kModel), 3,
                  "cannot have children"},
        Malformed{"empty control", wrap("<ReactiveFallback/>", kModel), 3, "at least one child"},
        Malformed{"control attribute",
                  wrap("<ReactiveFallback id=\"x\"><On object=\"a\"/></ReactiveFallback>", kModel),
                  3, "takes no attribute 'id'"},
        Malformed{
            "expansion on a sequence",
            wrap("<ReactiveSequence _expansion=\"true\"><On object=\"a\"/></ReactiveSequence>",
                 kModel),
            3, "takes no attribute '_expansion'"},
        Malformed{"expansion not a boolean",
                  wrap("<ReactiveFallback _expansion=\"yes\"><On object=\"a\"/></ReactiveFallback>",
                       kModel),
                  3, "true or false, not 'yes'"},
        Malformed{"expansion of no condition",
                  wrap("<ReactiveFallback _expansion=\"true\">\n<ReactiveSequence><On "
                       "object=\"a\"/></ReactiveSequence></ReactiveFallback>",
                       kModel),
                  3, "first child is the condition it expands"},
        Malformed{"blackboard value", wrap("<On object=\"{target}\"/>", kModel), 3, "blackboard"},
        Malformed{"reserved port", wrap("<On _skipIf=\"x\"/>", kModel), 3,
                  "port '_skipIf' of On is not declared"},
        Malformed{"model twice", wrap("<On object=\"a\"/>", kModel + "\n" + kModel), 7,
                  "declared twice"},
        Malformed{"model without ID", wrap("<On object=\"a\"/>", "<Action/>"), 6, "needs an ID"},
        Malformed{
            "output port",
            wrap("<On object=\"a\"/>", "<Action ID=\"X\">\n<output_port name=\"y\"/></Action>"), 7,
            "input ports only"},
        Malformed{"port without name",
                  wrap("<On object=\"a\"/>", "<Action ID=\"X\"><input_port/></Action>"), 6,
                  "needs a name"},
        Malformed{"built-in type",
                  wrap("<Sleep msec=\"1\"/>",
                       "<Action ID=\"Sleep\"><input_port name=\"msec\"/></Action>"),
                  3, "built-in"},
        Malformed{"decorator",
                  wrap("<Inverter>\n<On object=\"a\"/></Inverter>",
                       kModel + "<Decorator ID=\"Inverter\"/>"),
                  3, "is a Decorator"},
        Malformed{"too deep", wrap(deep(1200), kModel), 3, "too deep"}),
    [](const ::testing::TestParamInfo<Malformed>& info) {
      std::string name = info.param.what;
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(Xml, WritesAndReadsTheDeepestLoadableTree) {
  auto chain = [](int levels) {
    std::unique_ptr<Node> node = condition("On", {{"object", "a"}});
    for (int i = 1; i < levels; ++i) node = sequence(std::move(node));
    return Tree(std::move(node));
  };
  const Tree deepest = chain(kMaxXmlTreeDepth);
  EXPECT_EQ(parse_xml(write_xml(deepest), "deep.xml").tree.size(), deepest.size());
  EXPECT_THROW(write_xml(chain(kMaxXmlTreeDepth + 1)), std::length_error);
}

TEST(Xml, RejectsASecondTree) {
  const std::string xml =
      "<root BTCPP_format=\"4\">\n<BehaviorTree ID=\"A\"><On/></BehaviorTree>\n"
      "<BehaviorTree ID=\"B\"><On/></BehaviorTree>\n</root>";
  try {
    parse_xml(xml, "two.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(e.reason().find("more than one"), std::string::npos);
  }
}

TEST(Xml, ReadsAFileAndReportsAMissingOne) {
  EXPECT_THROW(read_xml_file("/nonexistent/tree.xml"), InputError);
  LoadedTree loaded = read_xml_file(std::string(LLMBT_DATA) + "/trees/paper_hard_case.xml");
  EXPECT_GT(loaded.tree.size(), 10u);
}

}  // namespace
}  // namespace llmbt::bt
