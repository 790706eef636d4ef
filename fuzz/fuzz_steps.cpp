// The Parser (tagger and keyword parsing) on any answer, against the shipped household scene.
#include "fuzz_target.hpp"
#include "llmbt/atl/atl.hpp"
#include "llmbt/error.hpp"
#include "llmbt/map/map_xml.hpp"
#include "llmbt/parser/parser.hpp"

namespace {

struct Scene {
  llmbt::parser::Parser parser{
      llmbt::parser::Tagger::load(llmbt_fuzz::data_path("models/parser")),
      llmbt::parser::KeywordParser(llmbt_fuzz::data_path("parser/keywords.yaml"))};
  llmbt::map::SemanticMap map =
      llmbt::map::read_map_file(llmbt_fuzz::data_path("scenes/household_service.xml"));
  llmbt::atl::Library atl =
      llmbt::atl::load_library(llmbt_fuzz::data_path("atl/mobile_manipulator.yaml"));
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Scene scene;
  try {
    (void)scene.parser.parse(llmbt_fuzz::text_of(data, size), scene.map, scene.atl);
  } catch (const llmbt::InputError&) {
  }
  return 0;
}
