#pragma once
// The keyword tagger: the text of descriptive steps -> one label per word, by WordPiece and the
// token classifier. Each line is classified on its own (a line longer than the model's window
// in windows of whole words); a word takes the label of its first piece.

#include <string>
#include <string_view>
#include <vector>

#include "llmbt/parser/label.hpp"
#include "llmbt/parser/model.hpp"
#include "llmbt/parser/wordpiece.hpp"

namespace llmbt::parser {

struct TaggedText {
  std::vector<std::string> words;  ///< basic tokenization, case kept
  std::vector<Label> labels;       ///< one per word
  std::vector<int> lines;          ///< the 1-based line of each word
};

class Tagger {
 public:
  /// A model directory: config.json, model.safetensors, vocab.txt. Throws InputError for a
  /// missing or bad file, or a class name that is not one of the parser's labels.
  static Tagger load(const std::string& model_dir);
  /// Throws std::invalid_argument when the model's classes are not the parser's labels or its
  /// vocabulary size differs from the tokenizer's.
  Tagger(WordPiece tokenizer, TokenClassifier model);

  TaggedText tag(std::string_view text) const;

  const TokenClassifier& model() const { return model_; }
  const WordPiece& tokenizer() const { return tokenizer_; }

 private:
  void tag_line(const std::vector<std::string>& words, std::vector<Label>& labels) const;

  WordPiece tokenizer_;
  TokenClassifier model_;
  std::vector<Label> classes_;  ///< class id -> label
};

}  // namespace llmbt::parser
