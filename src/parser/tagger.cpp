#include "llmbt/parser/tagger.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "../common/answer_text.hpp"
#include "llmbt/error.hpp"

namespace llmbt::parser {
namespace {

std::vector<Label> classes_of(const ModelConfig& config) {
  std::vector<Label> out;
  for (const auto& name : config.labels) {
    const auto label = label_from_string(name);
    if (!label) throw std::invalid_argument("class '" + name + "' is not a parser label");
    out.push_back(*label);
  }
  return out;
}

}  // namespace

Tagger Tagger::load(const std::string& model_dir) {
  TokenClassifier model = TokenClassifier::load(model_dir);
  const std::string config = model_dir + "/config.json";
  for (const auto& name : model.config().labels)
    if (!label_from_string(name))
      throw InputError(
          config, 0,
          "class '" + name + "' is not one of the parser's labels (O, B-Action, B-Target, ...)");
  const std::string vocab_path = model_dir + "/vocab.txt";
  Vocab vocab = Vocab::read_file(vocab_path);
  if (vocab.size() != model.config().vocab_size)
    throw InputError(vocab_path, 0,
                     std::to_string(vocab.size()) + " tokens, but the model has " +
                         std::to_string(model.config().vocab_size));
  return Tagger(WordPiece(std::move(vocab)), std::move(model));
}

Tagger::Tagger(WordPiece tokenizer, TokenClassifier model)
    : tokenizer_(std::move(tokenizer)),
      model_(std::move(model)),
      classes_(classes_of(model_.config())) {
  if (tokenizer_.vocab().size() != model_.config().vocab_size)
    throw std::invalid_argument("the vocabulary and the model differ in size");
}

namespace {

// The words of a line cut where its inline items begin (inline_item_starts), or whole.
std::vector<std::vector<std::string>> inline_items(const std::vector<std::string>& words,
                                                   std::string_view line) {
  const std::size_t items = detail::inline_item_starts(line).size() + 1;
  std::vector<std::vector<std::string>> out(1);
  for (std::size_t i = 0; i < words.size(); ++i) {
    // An item's number after the full stop that ends the item before it: "burner . 2 ."
    const bool opens = items > 1 && out.size() < items && i + 1 < words.size() && i > 0 &&
                       words[i] == std::to_string(out.size() + 1) && words[i + 1] == "." &&
                       words[i - 1] == ".";
    if (opens && !out.back().empty()) out.emplace_back();
    out.back().push_back(words[i]);
  }
  return out;
}

}  // namespace

TaggedText Tagger::tag(std::string_view text) const {
  std::vector<std::string_view> lines;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    lines.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  // A paragraph wrapped in the middle of a sentence ("then put it\ndown on layer 3") is one
  // line: a line that does not end a sentence continues on a next line that opens in lower case,
  // unless that one opens a list item ("step 2 - ...").
  auto continues = [&](std::size_t i) {
    const auto first = lines[i].find_first_not_of(" \t");
    return first != std::string_view::npos &&
           std::islower(static_cast<unsigned char>(lines[i][first])) != 0 &&
           !detail::opens_list_item(lines[i]);
  };
  TaggedText out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::vector<std::string> words = basic_tokenize(lines[i], false);
    const int line = static_cast<int>(i) + 1;
    while (!words.empty() && std::string_view(".!?:").find(words.back()) == std::string::npos &&
           i + 1 < lines.size() && continues(i + 1)) {
      auto more = basic_tokenize(lines[++i], false);
      std::move(more.begin(), more.end(), std::back_inserter(words));
    }
    if (words.empty()) continue;
    // "1. open the cupboard. 2. light the burner. 3. ...": each inline item is tagged alone,
    // as the lines of a list are.
    for (const auto& item : inline_items(words, lines[i])) {
      std::vector<Label> labels;
      tag_line(item, labels);
      out.lines.insert(out.lines.end(), item.size(), line);
      out.words.insert(out.words.end(), item.begin(), item.end());
      out.labels.insert(out.labels.end(), labels.begin(), labels.end());
    }
  }
  return out;
}

// Windows of whole words that fit the model with [CLS] and [SEP]; a single word with more
// pieces than that keeps its first ones (only a nonsense word can have so many).
void Tagger::tag_line(const std::vector<std::string>& words, std::vector<Label>& labels) const {
  const auto window = static_cast<std::size_t>(model_.config().max_positions - 2);
  const std::size_t n_classes = classes_.size();
  const Encoding all = tokenizer_.encode_words(words, /*add_special=*/false);
  const int cls = tokenizer_.vocab().id(kCls), sep = tokenizer_.vocab().id(kSep);
  std::size_t piece = 0;
  while (piece < all.ids.size()) {
    std::vector<int> ids{cls};
    std::vector<bool> starts{false};
    for (; piece < all.ids.size(); ++piece) {
      const bool start = all.word_start[piece];
      if (ids.size() - 1 == window) {
        if (!start) continue;  // the rest of an overlong word
        break;
      }
      if (start && ids.size() > 1) {  // does the whole word still fit?
        std::size_t end = piece + 1;
        while (end < all.ids.size() && !all.word_start[end]) ++end;
        if (ids.size() - 1 + (end - piece) > window) break;
      }
      ids.push_back(all.ids[piece]);
      starts.push_back(start);
    }
    ids.push_back(sep);
    starts.push_back(false);
    const std::vector<float> scores = model_.logits(ids);
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (!starts[i]) continue;
      const auto row = scores.begin() + static_cast<long>(i * n_classes);
      labels.push_back(classes_[static_cast<std::size_t>(
          std::max_element(row, row + static_cast<long>(n_classes)) - row)]);
    }
  }
}

}  // namespace llmbt::parser
