// The PCD and PLY readers on any bytes: the first byte picks the reader.
#include "fuzz_target.hpp"
#include "llmbt/error.hpp"
#include "llmbt/perception/point_cloud.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string bytes = llmbt_fuzz::text_of(data + 1, size - 1);
  try {
    if (data[0] & 1)
      (void)llmbt::perception::parse_ply(bytes, "f.ply");
    else
      (void)llmbt::perception::parse_pcd(bytes, "f.pcd");
  } catch (const llmbt::InputError&) {
  }
  return 0;
}
