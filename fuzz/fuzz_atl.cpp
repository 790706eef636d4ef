// The Action Template Library reader on any bytes.
#include "fuzz_target.hpp"
#include "llmbt/atl/atl.hpp"
#include "llmbt/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)llmbt::atl::parse_library(llmbt_fuzz::text_of(data, size), "f");
  } catch (const llmbt::InputError&) {
  }
  return 0;
}
