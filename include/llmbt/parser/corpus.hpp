#pragma once
// The parser's labeled corpus: descriptive step lists as language models write them, each
// word labeled with its keyword role (paper, section IV.C), generated from the phrasings in
// data/parser/corpus.yaml and the names in the scene maps. Deterministic for a seed.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "llmbt/parser/label.hpp"

namespace llmbt::parser {

/// One step as generated: what a keyword parser should recover from it.
struct Step {
  std::string action;  ///< the action lemma of corpus.yaml: "pick", "place", "move_to", "open", or
                       /// "unknown" for a step a parser must report (an unknown verb or object)
  std::string template_id;            ///< the step template it was written with
  std::optional<std::string> target;  ///< map ids the spans name (a pronoun: its referent)
  std::vector<std::string> targets;   ///< all targets when a step names several (target: the first)
  std::optional<std::string> destination;
  std::optional<std::string> location;
  bool target_is_pronoun = false;
};

/// One answer: its text, its words (punctuation split off, case kept) and one label per word.
struct Example {
  std::string scene;  ///< the map's scene attribute
  std::string text;
  std::vector<std::string> words;
  std::vector<Label> labels;
  std::vector<int> lines;   ///< the 1-based line of each word in `text`; empty from CoNLL
  std::vector<Step> steps;  ///< empty for an example read from CoNLL
};

struct Corpus {
  std::vector<Example> train;
  std::vector<Example> dev;
  std::vector<Example> test;
};

struct CorpusOptions {
  std::uint64_t seed = 1;
  int train_size = 2000;
  int dev_size = 200;
  int test_size = 200;
};

/// The phrasings, read from corpus.yaml; opaque here, see corpus.cpp.
struct CorpusSpec;

class CorpusGenerator {
 public:
  /// Reads the spec at `spec_path` and the scene maps it lists (relative to `data_dir`).
  /// Throws InputError for a bad spec or map.
  CorpusGenerator(const std::string& spec_path, const std::string& data_dir);
  ~CorpusGenerator();
  CorpusGenerator(CorpusGenerator&&) noexcept;
  CorpusGenerator& operator=(CorpusGenerator&&) noexcept;

  /// Train never uses a held-out template or list marker; dev and test use all of them.
  Corpus generate(const CorpusOptions& options) const;

  /// Ids of the held-out step templates and list markers (the marker's text).
  std::vector<std::string> held_out_templates() const;
  std::vector<std::string> held_out_markers() const;

 private:
  std::unique_ptr<CorpusSpec> spec_;
};

/// CoNLL: `word<TAB>label` per line, a blank line after each example. Keeps words and labels
/// only. read_conll throws InputError(source, line, reason) for a malformed line.
std::string write_conll(const std::vector<Example>& examples);
std::vector<Example> read_conll(std::string_view text, const std::string& source);

}  // namespace llmbt::parser
