// The BehaviorTree.CPP v4 XML reader on any bytes; what it reads is written back and read again.
#include "fuzz_target.hpp"
#include "llmbt/bt/render.hpp"
#include "llmbt/bt/xml.hpp"
#include "llmbt/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const llmbt::bt::LoadedTree t = llmbt::bt::parse_xml(llmbt_fuzz::text_of(data, size), "f");
    (void)llmbt::bt::to_text(t.tree);
    (void)llmbt::bt::parse_xml(llmbt::bt::write_xml(t.tree, t.tree_id), "written");
  } catch (const llmbt::InputError&) {
  } catch (const std::length_error&) {  // write_xml: deeper than BehaviorTree.CPP reads
  }
  return 0;
}
