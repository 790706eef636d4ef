// The semantic map reader (and validator) on any bytes.
#include "fuzz_target.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    // parse_map validates; what it accepts is written back and must read again.
    const llmbt::map::SemanticMap m = llmbt::map::parse_map(llmbt_fuzz::text_of(data, size), "f");
    (void)llmbt::map::parse_map(llmbt::map::write_map(m), "written");
  } catch (const llmbt::InputError&) {
  }
  return 0;
}
