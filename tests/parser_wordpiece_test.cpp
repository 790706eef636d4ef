// WordPiece: basic tokenization, greedy pieces, [UNK], vocab.txt, vocabulary building, labels.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "llmbt/error.hpp"
#include "llmbt/parser/corpus.hpp"
#include "llmbt/parser/wordpiece.hpp"

namespace llmbt::parser {
namespace {

using Strings = std::vector<std::string>;

Vocab hand_vocab() {
  return Vocab(Strings{"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]", "un", "##aff", "##able",
                       "want", "##want", "##ed", "runn", "##ing", ",", ".", "pick", "the", "red"});
}

TEST(WordPiece, BasicTokenizationLowerCasesAndSplitsPunctuation) {
  EXPECT_EQ(basic_tokenize("Step 1: Pick up the RED block."),
            (Strings{"step", "1", ":", "pick", "up", "the", "red", "block", "."}));
  EXPECT_EQ(basic_tokenize("  step-by-step\t(2)\n", false),
            (Strings{"step", "-", "by", "-", "step", "(", "2", ")"}));
}

TEST(WordPiece, GreedyLongestMatchFirst) {
  const WordPiece wp(hand_vocab());
  EXPECT_EQ(wp.tokenize_word("unaffable"), (Strings{"un", "##aff", "##able"}));
  EXPECT_EQ(wp.tokenize("UNwanted, running."),
            (Strings{"un", "##want", "##ed", ",", "runn", "##ing", "."}));
}

TEST(WordPiece, UnmatchableAndOverlongWordsAreUnk) {
  const WordPiece wp(hand_vocab(), {true, 8});
  EXPECT_EQ(wp.tokenize("the xyz red"), (Strings{"the", "[UNK]", "red"}));
  EXPECT_EQ(wp.tokenize_word("unaffable"), (Strings{"[UNK]"}));  // 9 characters > 8
}

TEST(WordPiece, EncodeReportsWordsAndAlignsLabels) {
  const WordPiece wp(hand_vocab());
  const Encoding e = wp.encode_words({"Pick", "unaffable", "."});
  EXPECT_EQ(e.pieces, (Strings{"[CLS]", "pick", "un", "##aff", "##able", ".", "[SEP]"}));
  EXPECT_EQ(e.word_index, (std::vector<int>{-1, 0, 1, 1, 1, 2, -1}));
  EXPECT_EQ(e.ids.front(), 2);
  EXPECT_EQ(align_labels(e, {1, 2, 0}), (std::vector<int>{-100, 1, 2, -100, -100, 0, -100}));
}

// Found by fuzz_steps: a word the basic tokenizer keeps nothing of (here a control byte) had no
// piece, so every later word took its neighbour's label and the parser read past the labels.
TEST(WordPiece, AWordOfNothingTheTokenizerKeepsIsUnk) {
  const WordPiece wp(hand_vocab());
  const Encoding e = wp.encode_words({"pick", "\x01\x02", "red"});
  EXPECT_EQ(e.pieces, (Strings{"[CLS]", "pick", "[UNK]", "red", "[SEP]"}));
  EXPECT_EQ(std::count(e.word_start.begin(), e.word_start.end(), true), 3);
}

TEST(WordPiece, VocabRoundTrip) {
  const Vocab vocab = hand_vocab();
  const Vocab back = Vocab::parse(vocab.write(), "vocab.txt");
  EXPECT_EQ(back.tokens(), vocab.tokens());
  EXPECT_EQ(back.id("##aff"), 6);
  const auto path = std::filesystem::temp_directory_path() / "llmbt_parser_vocab.txt";
  vocab.write_file(path.string());
  EXPECT_EQ(Vocab::read_file(path.string()).tokens(), vocab.tokens());
  std::filesystem::remove(path);
}

void expect_bad_vocab(const std::string& text, int line, const std::string& reason_part) {
  try {
    Vocab::parse(text, "v.txt");
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.reason().find(reason_part), std::string::npos) << e.what();
  }
}

TEST(WordPiece, BadVocabFileNamesTheLine) {
  const std::string specials = "[PAD]\n[UNK]\n[CLS]\n[SEP]\n[MASK]\n";
  expect_bad_vocab(specials + "a\n\nb\n", 7, "empty");
  expect_bad_vocab(specials + "a\nb c\n", 7, "whitespace");
  expect_bad_vocab(specials + "a\nb\na\n", 8, "duplicate");
  expect_bad_vocab("[PAD]\n[UNK]\n[CLS]\n[SEP]\na\n", 0, "[MASK]");
  EXPECT_THROW(Vocab::read_file("/nonexistent/vocab.txt"), InputError);
}

TEST(WordPiece, BuildVocabIsOrderedAndBounded) {
  const Strings words{"block", "Block", "ball", "ball", "ball", "cube"};
  const Vocab full = build_vocab(words);
  EXPECT_EQ(full.token(0), "[PAD]");
  EXPECT_EQ(full.token(4), "[MASK]");
  // Whole words by falling frequency, ties in byte order, after the characters.
  const auto& t = full.tokens();
  const auto at = [&](const char* w) { return full.id(w); };
  EXPECT_LT(at("##u"), at("ball"));
  EXPECT_LT(at("ball"), at("block"));
  EXPECT_LT(at("block"), at("cube"));
  EXPECT_EQ(t, build_vocab(words).tokens());
  const Vocab frequent = build_vocab(words, {3, 1000});
  EXPECT_TRUE(frequent.contains("ball"));
  EXPECT_FALSE(frequent.contains("block"));
  EXPECT_EQ(build_vocab(words, {1, full.size() - 1}).size(), full.size() - 1);
  EXPECT_THROW(build_vocab(words, {1, 6}), std::invalid_argument);
}

TEST(WordPiece, BuiltVocabCoversTheCorpusWithoutUnk) {
  const CorpusGenerator generator(std::string(LLMBT_DATA) + "/parser/corpus.yaml", LLMBT_DATA);
  const Corpus corpus = generator.generate({5, 300, 50, 50});
  Strings words;
  for (const auto* split : {&corpus.train, &corpus.dev, &corpus.test})
    for (const auto& e : *split) words.insert(words.end(), e.words.begin(), e.words.end());
  // A small limit: rare words fall back to pieces, still never to [UNK].
  const WordPiece wp(build_vocab(words, {2, 150}));
  for (const auto* split : {&corpus.train, &corpus.dev, &corpus.test}) {
    for (const auto& e : *split) {
      const Encoding enc = wp.encode_words(e.words);
      for (const auto& piece : enc.pieces) ASSERT_NE(piece, "[UNK]") << e.text;
      EXPECT_EQ(enc.word_index[enc.word_index.size() - 2] + 1, static_cast<int>(e.words.size()));
    }
  }
}

}  // namespace
}  // namespace llmbt::parser
