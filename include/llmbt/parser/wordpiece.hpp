#pragma once
// A BERT-compatible WordPiece tokenizer: basic tokenization (lower-casing, splitting on
// whitespace and punctuation), then greedy longest-match-first pieces with `##` continuations,
// and `[UNK]` for a word no pieces spell. vocab.txt holds one token per line; id = line - 1.

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace llmbt::parser {

inline constexpr std::string_view kPad = "[PAD]";
inline constexpr std::string_view kUnk = "[UNK]";
inline constexpr std::string_view kCls = "[CLS]";
inline constexpr std::string_view kSep = "[SEP]";
inline constexpr std::string_view kMask = "[MASK]";

/// Splits on whitespace and around every ASCII punctuation character (each is a word of its
/// own), lower-casing ASCII letters when asked. Other bytes (UTF-8) are kept as they are.
std::vector<std::string> basic_tokenize(std::string_view text, bool lower_case = true);

class Vocab {
 public:
  Vocab() = default;
  /// Tokens in id order; throws std::invalid_argument for an empty or duplicate token.
  explicit Vocab(std::vector<std::string> tokens);

  /// Throws InputError(path, line, reason): unreadable file, empty line, a token with
  /// whitespace, a duplicate token, a missing special token (line 0).
  static Vocab read_file(const std::string& path);
  static Vocab parse(std::string_view text, const std::string& source);
  /// One token per line, each line ending with a newline.
  std::string write() const;
  void write_file(const std::string& path) const;

  int size() const { return static_cast<int>(tokens_.size()); }
  bool contains(std::string_view token) const { return id(token) >= 0; }
  /// -1 when absent.
  int id(std::string_view token) const;
  const std::string& token(int id) const { return tokens_.at(static_cast<std::size_t>(id)); }
  const std::vector<std::string>& tokens() const { return tokens_; }

 private:
  std::vector<std::string> tokens_;
  std::map<std::string, int, std::less<>> ids_;
};

struct VocabBuildOptions {
  int min_frequency = 1;  ///< whole words seen fewer times are left to pieces
  int max_size = 30522;   ///< BERT-base's size
};

/// The special tokens, then every character of the words and its `##` form (so any word of the
/// corpus tokenizes without [UNK]), then whole words by falling frequency (ties in byte order)
/// while they fit. Words are basic-tokenized (lower-cased) first. Deterministic. Throws
/// std::invalid_argument when max_size cannot hold the specials and characters.
Vocab build_vocab(const std::vector<std::string>& words, const VocabBuildOptions& options = {});

struct WordPieceOptions {
  bool lower_case = true;
  int max_chars_per_word = 100;  ///< longer words become [UNK], as in BERT
};

/// The pieces of a list of words, with [CLS] and [SEP] around them when asked.
struct Encoding {
  std::vector<std::string> pieces;
  std::vector<int> ids;
  std::vector<int> word_index;   ///< the word each piece came from; -1 for [CLS] and [SEP]
  std::vector<bool> word_start;  ///< true for the first piece of a word
};

class WordPiece {
 public:
  /// Throws std::invalid_argument when the vocabulary lacks a special token.
  explicit WordPiece(Vocab vocab, WordPieceOptions options = {});

  /// The pieces of one word (already split off by basic tokenization).
  std::vector<std::string> tokenize_word(std::string_view word) const;
  /// Basic tokenization, then the pieces of every word.
  std::vector<std::string> tokenize(std::string_view text) const;
  /// Each word is basic-tokenized and split into pieces; all its pieces carry its index.
  Encoding encode_words(const std::vector<std::string>& words, bool add_special = true) const;

  const Vocab& vocab() const { return vocab_; }

 private:
  Vocab vocab_;
  WordPieceOptions options_;
};

/// One label per piece: the first piece of a word carries the word's label, every other piece
/// (continuations, [CLS], [SEP]) gets `ignore` (-100, what a loss skips).
std::vector<int> align_labels(const Encoding& encoding, const std::vector<int>& word_labels,
                              int ignore = -100);

}  // namespace llmbt::parser
