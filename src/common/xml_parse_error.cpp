#include "xml_parse_error.hpp"

#include <algorithm>
#include <string_view>

namespace llmbt::detail {
namespace {

std::string describe(tinyxml2::XMLError error, const std::string& root) {
  using namespace tinyxml2;
  switch (error) {
    case XML_ERROR_PARSING_ATTRIBUTE:
      return "malformed or duplicate attribute";
    case XML_ERROR_MISMATCHED_ELEMENT:
      return "element is not closed or its end tag does not match";
    case XML_ERROR_PARSING_ELEMENT:
      return "malformed element";
    case XML_ERROR_PARSING_TEXT:
      return "malformed text (text outside the root element, or a stray '<' or '&')";
    case XML_ERROR_PARSING_CDATA:
      return "malformed CDATA section";
    case XML_ERROR_PARSING_COMMENT:
      return "malformed comment";
    case XML_ERROR_PARSING_DECLARATION:
      return "malformed or misplaced <?xml ...?> declaration";
    case XML_ERROR_PARSING_UNKNOWN:
      return "malformed <!...> construct";
    case XML_ERROR_EMPTY_DOCUMENT:
      return "empty document (expected a <" + root + "> element)";
    case XML_ELEMENT_DEPTH_EXCEEDED:
      return "elements nested too deep";
    case XML_ERROR_PARSING:
      return "malformed markup";
    default:
      return XMLDocument::ErrorIDToName(error);
  }
}

}  // namespace

InputError xml_parse_error(const tinyxml2::XMLDocument& doc, const std::string& source,
                           const std::string& root) {
  std::string what = describe(doc.ErrorID(), root);
  // tinyxml2's ErrorStr() ends with ": XMLElement name=foo" when it knows the element.
  const std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
  std::string detail;
  if (auto pos = full.find("Line number="); pos != std::string::npos)
    if (auto colon = full.find(": ", pos); colon != std::string::npos)
      detail = full.substr(colon + 2);
  constexpr std::string_view kElement = "XMLElement name=";
  if (detail.starts_with(kElement))
    what += " in <" + detail.substr(kElement.size()) + ">";
  else if (!detail.empty() && doc.ErrorID() != tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED)
    what += " (" + detail + ")";
  return InputError(source, std::max(doc.ErrorLineNum(), 1), "malformed XML: " + what);
}

}  // namespace llmbt::detail
