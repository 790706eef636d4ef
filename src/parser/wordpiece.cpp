// WordPiece tokenization as BERT does it (BasicTokenizer + WordpieceTokenizer), ASCII rules
// for case and punctuation; other UTF-8 characters are kept whole and never split.
#include "llmbt/parser/wordpiece.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <stdexcept>

#include "../common/read_file.hpp"
#include "llmbt/error.hpp"

namespace llmbt::parser {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// BERT treats every non-alphanumeric printable ASCII character as punctuation.
bool is_punct(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u >= 33 && u <= 47) || (u >= 58 && u <= 64) || (u >= 91 && u <= 96) ||
         (u >= 123 && u <= 126);
}

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// Byte offsets where a UTF-8 character starts, plus the end.
std::vector<std::size_t> char_starts(std::string_view word) {
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < word.size(); ++i)
    if ((static_cast<unsigned char>(word[i]) & 0xC0) != 0x80) starts.push_back(i);
  starts.push_back(word.size());
  return starts;
}

const std::vector<std::string_view> kSpecials{kPad, kUnk, kCls, kSep, kMask};

}  // namespace

std::vector<std::string> basic_tokenize(std::string_view text, bool lower_case) {
  std::vector<std::string> words;
  std::string current;
  auto flush = [&] {
    if (!current.empty()) words.push_back(std::move(current));
    current.clear();
  };
  for (char c : text) {
    if (is_space(c)) {
      flush();
    } else if (is_punct(c)) {
      flush();
      words.emplace_back(1, c);
    } else {
      current += lower_case ? lower(c) : c;
    }
  }
  flush();
  return words;
}

Vocab::Vocab(std::vector<std::string> tokens) : tokens_(std::move(tokens)) {
  for (std::size_t i = 0; i < tokens_.size(); ++i) {
    if (tokens_[i].empty()) throw std::invalid_argument("empty vocabulary token");
    if (!ids_.emplace(tokens_[i], static_cast<int>(i)).second)
      throw std::invalid_argument("duplicate vocabulary token " + tokens_[i]);
  }
}

int Vocab::id(std::string_view token) const {
  const auto it = ids_.find(token);
  return it == ids_.end() ? -1 : it->second;
}

Vocab Vocab::parse(std::string_view text, const std::string& source) {
  std::vector<std::string> tokens;
  std::map<std::string, int, std::less<>> first_line;
  int line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string token(text.substr(pos, end - pos));
    pos = end + 1;
    ++line;
    if (!token.empty() && token.back() == '\r') token.pop_back();
    if (token.empty()) throw InputError(source, line, "empty token");
    if (std::any_of(token.begin(), token.end(), is_space))
      throw InputError(source, line, "token '" + token + "' contains whitespace");
    const auto [it, fresh] = first_line.emplace(token, line);
    if (!fresh)
      throw InputError(
          source, line,
          "duplicate token '" + token + "' (first on line " + std::to_string(it->second) + ")");
    tokens.push_back(std::move(token));
  }
  for (const auto special : kSpecials)
    if (!first_line.count(special))
      throw InputError(source, 0, "missing special token " + std::string(special));
  return Vocab(std::move(tokens));
}

Vocab Vocab::read_file(const std::string& path) {
  return parse(detail::read_text_file(path), path);
}

std::string Vocab::write() const {
  std::string out;
  for (const auto& token : tokens_) out += token + "\n";
  return out;
}

void Vocab::write_file(const std::string& path) const {
  std::ofstream out(path, std::ios::binary);
  out << write();
  if (!out) throw InputError(path, 0, "cannot write the file");
}

Vocab build_vocab(const std::vector<std::string>& words, const VocabBuildOptions& options) {
  std::map<std::string, int> counts;
  std::set<std::string> chars;
  for (const auto& raw : words) {
    for (auto& word : basic_tokenize(raw)) {
      const auto starts = char_starts(word);
      for (std::size_t i = 0; i + 1 < starts.size(); ++i)
        chars.insert(word.substr(starts[i], starts[i + 1] - starts[i]));
      ++counts[word];
    }
  }
  std::vector<std::string> tokens(kSpecials.begin(), kSpecials.end());
  for (const auto& c : chars) tokens.push_back(c);
  for (const auto& c : chars) tokens.push_back("##" + c);
  if (static_cast<int>(tokens.size()) > options.max_size)
    throw std::invalid_argument("max_size " + std::to_string(options.max_size) +
                                " cannot hold the " + std::to_string(tokens.size()) +
                                " special and character tokens");
  std::vector<std::pair<std::string, int>> ranked;
  const std::set<std::string> taken(tokens.begin(), tokens.end());
  for (const auto& [word, count] : counts)
    if (count >= options.min_frequency && !taken.count(word)) ranked.emplace_back(word, count);
  // Stable sort over the byte-ordered map: ties stay in byte order.
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  for (const auto& [word, count] : ranked) {
    if (static_cast<int>(tokens.size()) >= options.max_size) break;
    tokens.push_back(word);
  }
  return Vocab(std::move(tokens));
}

WordPiece::WordPiece(Vocab vocab, WordPieceOptions options)
    : vocab_(std::move(vocab)), options_(options) {
  for (const auto special : kSpecials)
    if (!vocab_.contains(special))
      throw std::invalid_argument("the vocabulary lacks " + std::string(special));
}

std::vector<std::string> WordPiece::tokenize_word(std::string_view word) const {
  const auto starts = char_starts(word);
  const std::size_t n = starts.size() - 1;
  if (static_cast<int>(n) > options_.max_chars_per_word) return {std::string(kUnk)};
  std::vector<std::string> pieces;
  // Greedy: at each start, the longest piece the vocabulary has; none means the word is [UNK].
  for (std::size_t begin = 0; begin < n;) {
    std::size_t end = n;
    std::string piece;
    for (; end > begin; --end) {
      piece = (begin > 0 ? "##" : "") +
              std::string(word.substr(starts[begin], starts[end] - starts[begin]));
      if (vocab_.contains(piece)) break;
    }
    if (end == begin) return {std::string(kUnk)};
    pieces.push_back(std::move(piece));
    begin = end;
  }
  return pieces;
}

std::vector<std::string> WordPiece::tokenize(std::string_view text) const {
  std::vector<std::string> pieces;
  for (const auto& word : basic_tokenize(text, options_.lower_case))
    for (auto& piece : tokenize_word(word)) pieces.push_back(std::move(piece));
  return pieces;
}

Encoding WordPiece::encode_words(const std::vector<std::string>& words, bool add_special) const {
  Encoding encoding;
  auto add = [&](std::string piece, int word, bool start) {
    encoding.ids.push_back(vocab_.id(piece));
    encoding.pieces.push_back(std::move(piece));
    encoding.word_index.push_back(word);
    encoding.word_start.push_back(start);
  };
  if (add_special) add(std::string(kCls), -1, false);
  for (std::size_t w = 0; w < words.size(); ++w) {
    bool start = true;
    for (const auto& sub : basic_tokenize(words[w], options_.lower_case)) {
      for (auto& piece : tokenize_word(sub)) {
        add(std::move(piece), static_cast<int>(w), start);
        start = false;
      }
    }
    // A word of nothing the tokenizer keeps (control or invalid bytes) is still a word: one
    // label per word keeps every later word's label its own (found by fuzz_steps).
    if (start) add(std::string(kUnk), static_cast<int>(w), true);
  }
  if (add_special) add(std::string(kSep), -1, false);
  return encoding;
}

std::vector<int> align_labels(const Encoding& encoding, const std::vector<int>& word_labels,
                              int ignore) {
  std::vector<int> labels;
  labels.reserve(encoding.pieces.size());
  for (std::size_t i = 0; i < encoding.pieces.size(); ++i) {
    const int word = encoding.word_index[i];
    labels.push_back(encoding.word_start[i] ? word_labels.at(static_cast<std::size_t>(word))
                                            : ignore);
  }
  return labels;
}

}  // namespace llmbt::parser
