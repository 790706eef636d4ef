#include "llmbt/bt/xml.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <map>
#include <stdexcept>

#include "../common/read_file.hpp"
#include "../common/xml_parse_error.hpp"
#include "llmbt/error.hpp"

namespace llmbt::bt {
namespace {

using tinyxml2::XMLElement;

constexpr const char* kSequenceTag = "ReactiveSequence";
constexpr const char* kFallbackTag = "ReactiveFallback";
// Marks an expansion (Fallback::Role::Expansion). BehaviorTree.CPP keeps an attribute whose
// name starts with `_` and that it does not reserve among a node's other attributes.
constexpr const char* kExpansionAttribute = "_expansion";

const char* tag_of(const Node& node) {
  switch (node.kind()) {
    case NodeKind::Sequence:
      return kSequenceTag;
    case NodeKind::Fallback:
      return kFallbackTag;
    default:
      return static_cast<const Leaf&>(node).type().c_str();
  }
}

// --- writing ------------------------------------------------------------------------------

struct LeafModel {
  NodeKind kind;
  std::vector<std::string> ports;  // the union over all instances, in first-use order
};

XMLElement* write_node(tinyxml2::XMLDocument& doc, const Node& node,
                       std::map<std::string, LeafModel>& models) {
  XMLElement* element = doc.NewElement(tag_of(node));
  if (!node.name().empty()) element->SetAttribute("name", node.name().c_str());
  if (expanded_condition(node)) element->SetAttribute(kExpansionAttribute, "true");
  if (node.is_leaf()) {
    const auto& leaf = static_cast<const Leaf&>(node);
    auto [it, fresh] = models.try_emplace(leaf.type(), LeafModel{leaf.kind(), {}});
    if (!fresh && it->second.kind != leaf.kind())
      throw std::invalid_argument(leaf.type() + " is used both as a condition and an action");
    for (const Port& port : leaf.ports()) {
      element->SetAttribute(port.name.c_str(), port.value.c_str());
      auto& names = it->second.ports;
      if (std::find(names.begin(), names.end(), port.name) == names.end())
        names.push_back(port.name);
    }
  }
  for (const auto& child : node.children())
    element->InsertEndChild(write_node(doc, *child, models));
  return element;
}

// --- reading ------------------------------------------------------------------------------

struct Model {
  std::map<std::string, LeafModel> leaves;
  std::map<std::string, std::string> others;  // declared Control/Decorator/SubTree ids -> kind
};

class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const XMLElement* at, const std::string& reason) const {
    throw InputError(source_, at ? at->GetLineNum() : 0, reason);
  }

  Model read_model(const XMLElement* model_element) const {
    Model model;
    for (auto* entry = model_element->FirstChildElement(); entry;
         entry = entry->NextSiblingElement()) {
      const std::string kind = entry->Name();
      const char* id = entry->Attribute("ID");
      if (!id || !*id) fail(entry, "<" + kind + "> in <TreeNodesModel> needs an ID");
      if (kind != "Action" && kind != "Condition") {
        if (kind != "Control" && kind != "Decorator" && kind != "SubTree")
          fail(entry, "unknown element <" + kind + "> in <TreeNodesModel>");
        model.others[id] = kind;
        continue;
      }
      LeafModel leaf{kind == "Action" ? NodeKind::Action : NodeKind::Condition, {}};
      for (auto* port = entry->FirstChildElement(); port; port = port->NextSiblingElement()) {
        const std::string tag = port->Name();
        if (tag == "output_port" || tag == "inout_port")
          fail(port, std::string(id) + ": llmbt leaves take input ports only, not <" + tag + ">");
        if (tag != "input_port") fail(port, "unknown element <" + tag + "> in the model of " + id);
        const char* name = port->Attribute("name");
        if (!name || !*name) fail(port, std::string("an input_port of ") + id + " needs a name");
        if (std::find(leaf.ports.begin(), leaf.ports.end(), name) != leaf.ports.end())
          fail(port, std::string(id) + " declares port '" + name + "' twice");
        leaf.ports.emplace_back(name);
      }
      if (!model.leaves.emplace(id, std::move(leaf)).second)
        fail(entry, std::string(id) + " is declared twice in <TreeNodesModel>");
    }
    return model;
  }

  // Recursion is bounded: tinyxml2 rejects documents nested deeper than a few hundred levels.
  std::unique_ptr<Node> read_node(const XMLElement* element, const Model& model) const {
    const std::string tag = element->Name();
    std::unique_ptr<Node> node;
    if (tag == kSequenceTag || tag == kFallbackTag) {
      node = read_control(element, model, tag == kSequenceTag);
    } else {
      node = read_leaf(element, model, tag);
    }
    if (const char* name = element->Attribute("name")) node->set_name(name);
    return node;
  }

  std::unique_ptr<Node> read_control(const XMLElement* element, const Model& model,
                                     bool is_sequence) const {
    const bool expansion = control_attributes(element);
    std::unique_ptr<Control> control;
    if (is_sequence)
      control = std::make_unique<Sequence>();
    else
      control =
          std::make_unique<Fallback>(expansion ? Fallback::Role::Expansion : Fallback::Role::Plain);
    for (auto* child = element->FirstChildElement(); child; child = child->NextSiblingElement())
      control->add(read_node(child, model));
    if (control->children().empty())
      fail(element, std::string("<") + element->Name() + "> needs at least one child");
    if (expansion && control->children().front()->kind() != NodeKind::Condition)
      fail(element, std::string(kExpansionAttribute) +
                        "=\"true\" marks a Fallback whose first child is the condition it "
                        "expands; this one's is not a condition");
    return control;
  }

  // A control node takes `name`, and a Fallback `_expansion` ("true" or "false"): is it one?
  bool control_attributes(const XMLElement* element) const {
    bool expansion = false;
    for (auto* a = element->FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name(), value = a->Value();
      if (name == "name") continue;
      if (name != kExpansionAttribute || element->Name() != std::string(kFallbackTag))
        fail(element, std::string("<") + element->Name() + "> takes no attribute '" + name +
                          "' (only 'name'" +
                          (element->Name() == std::string(kFallbackTag) ? ", '_expansion')" : ")"));
      if (value != "true" && value != "false")
        fail(element, std::string(kExpansionAttribute) + " is true or false, not '" + value + "'");
      expansion = value == "true";
    }
    return expansion;
  }

  std::unique_ptr<Node> read_leaf(const XMLElement* element, const Model& model,
                                  const std::string& tag) const {
    auto it = model.leaves.find(tag);
    if (it == model.leaves.end()) fail(element, unknown_node_reason(tag, model));
    if (element->FirstChildElement()) fail(element, tag + " is a leaf and cannot have children");
    std::vector<Port> ports;
    for (auto* a = element->FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      if (name == "name") continue;
      const auto& declared = it->second.ports;
      if (std::find(declared.begin(), declared.end(), name) == declared.end())
        fail(element, "port '" + name + "' of " + tag + " is not declared in <TreeNodesModel>");
      ports.push_back({name, a->Value()});
    }
    try {
      if (it->second.kind == NodeKind::Action) return action(tag, std::move(ports));
      return condition(tag, std::move(ports));
    } catch (const std::invalid_argument& e) {
      fail(element, e.what());
    }
  }

  static std::string unknown_node_reason(const std::string& tag, const Model& model) {
    if (tag == "Sequence" || tag == "Fallback")
      return "<" + tag + "> is not reactive: llmbt trees use <Reactive" + tag + ">";
    if (tag == "Action" || tag == "Condition")
      return "write leaves in compact form (<Pick object=\"...\"/>), not <" + tag + " ID=...>";
    if (auto other = model.others.find(tag); other != model.others.end())
      return tag + " is a " + other->second +
             "; llmbt reads Action and Condition leaves under ReactiveSequence and "
             "ReactiveFallback";
    return "node '" + tag + "' is not declared in <TreeNodesModel>";
  }

 private:
  const std::string& source_;
};

}  // namespace

std::string write_xml(const Tree& tree, std::string_view tree_id) {
  int depth = 0;
  tree.visit([&](const Node&, int d) { depth = std::max(depth, d + 1); });
  if (depth > kMaxXmlTreeDepth)
    throw std::length_error("the tree has " + std::to_string(depth) +
                            " levels; BehaviorTree.CPP XML readers load at most " +
                            std::to_string(kMaxXmlTreeDepth));
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  root->SetAttribute("main_tree_to_execute", std::string(tree_id).c_str());
  doc.InsertEndChild(root);

  XMLElement* behavior_tree = doc.NewElement("BehaviorTree");
  behavior_tree->SetAttribute("ID", std::string(tree_id).c_str());
  root->InsertEndChild(behavior_tree);
  std::map<std::string, LeafModel> models;
  behavior_tree->InsertEndChild(write_node(doc, tree.root(), models));

  XMLElement* model = doc.NewElement("TreeNodesModel");
  root->InsertEndChild(model);
  for (const auto& [type, leaf] : models) {
    XMLElement* entry = doc.NewElement(leaf.kind == NodeKind::Action ? "Action" : "Condition");
    entry->SetAttribute("ID", type.c_str());
    for (const auto& port : leaf.ports) {
      XMLElement* port_element = doc.NewElement("input_port");
      port_element->SetAttribute("name", port.c_str());
      entry->InsertEndChild(port_element);
    }
    model->InsertEndChild(entry);
  }

  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

LoadedTree parse_xml(std::string_view xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw detail::xml_parse_error(doc, source, "root");
  Reader reader(source);
  const XMLElement* root = doc.RootElement();
  if (!root) throw InputError(source, 1, "no <root> element (expected BehaviorTree.CPP v4 XML)");
  if (std::string(root->Name()) != "root")
    reader.fail(root, "the root element must be <root>, not <" + std::string(root->Name()) + ">");
  const char* format = root->Attribute("BTCPP_format");
  if (!format || std::string(format) != "4")
    reader.fail(root, "<root> needs BTCPP_format=\"4\" (BehaviorTree.CPP v4 XML)");

  const XMLElement* model_element = nullptr;
  std::vector<const XMLElement*> trees;
  for (auto* child = root->FirstChildElement(); child; child = child->NextSiblingElement()) {
    const std::string tag = child->Name();
    if (tag == "BehaviorTree") {
      trees.push_back(child);
    } else if (tag == "TreeNodesModel") {
      if (model_element) reader.fail(child, "a second <TreeNodesModel>");
      model_element = child;
    } else {
      reader.fail(child, "unknown element <" + tag + "> under <root>" +
                             (tag == "include" ? " (includes are not supported)" : ""));
    }
  }
  if (trees.empty()) reader.fail(root, "no <BehaviorTree> in the file");
  if (trees.size() > 1)
    reader.fail(trees[1], "more than one <BehaviorTree>: llmbt reads files with one tree");
  const XMLElement* tree = trees.front();
  const char* id = tree->Attribute("ID");
  if (!id || !*id) reader.fail(tree, "<BehaviorTree> needs an ID");
  if (const char* main = root->Attribute("main_tree_to_execute"); main && std::string(main) != id)
    reader.fail(root, std::string("main_tree_to_execute=\"") + main +
                          "\" names no tree (the tree is \"" + id + "\")");
  const XMLElement* top = tree->FirstChildElement();
  if (!top || top->NextSiblingElement())
    reader.fail(tree, "<BehaviorTree> must hold exactly one node");
  const Model model = model_element ? reader.read_model(model_element) : Model{};
  return LoadedTree{id, Tree(reader.read_node(top, model))};
}

LoadedTree read_xml_file(const std::string& path) {
  return parse_xml(detail::read_text_file(path), path);
}

}  // namespace llmbt::bt
