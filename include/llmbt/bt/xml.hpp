#pragma once
// BehaviorTree.CPP v4 XML, the subset llmbt writes and reads back exactly:
//
//   <root BTCPP_format="4" main_tree_to_execute="MainTree">
//     <BehaviorTree ID="MainTree">
//       <ReactiveSequence> <On object="object_1" place="position_12"/> ... </ReactiveSequence>
//     </BehaviorTree>
//     <TreeNodesModel>
//       <Condition ID="On"> <input_port name="object"/> <input_port name="place"/> </Condition>
//     </TreeNodesModel>
//   </root>
//
// Leaves use the compact form, controls are ReactiveSequence / ReactiveFallback, and the model
// declares every leaf type with exactly the ports its instances use, so the file loads in
// BehaviorTree.CPP 4.x and opens in Groot2. write_xml(read_xml(write_xml(t))) == write_xml(t).

#include <string>
#include <string_view>

#include "llmbt/bt/tree.hpp"

namespace llmbt::bt {

/// tinyxml2, which BehaviorTree.CPP uses too, refuses documents nested deeper than 100
/// elements; with `<root>` and `<BehaviorTree>` around it, a tree may have this many levels.
inline constexpr int kMaxXmlTreeDepth = 97;

struct LoadedTree {
  std::string tree_id;  ///< the BehaviorTree ID
  Tree tree;
};

/// Throws std::length_error for a tree deeper than kMaxXmlTreeDepth: no reader could load it.
std::string write_xml(const Tree& tree, std::string_view tree_id = "MainTree");

/// Throws llmbt::InputError(source, line, reason) for anything outside the subset above.
LoadedTree parse_xml(std::string_view xml, const std::string& source);
LoadedTree read_xml_file(const std::string& path);

}  // namespace llmbt::bt
