// The parser's token classifier: safetensors files, configs, the Eigen forward pass against
// torch's logits for the shipped model, BERT and DistilBERT tensor names, and the tagger.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../src/parser/safetensors.hpp"
#include "llmbt/error.hpp"
#include "llmbt/parser/model.hpp"
#include "llmbt/parser/tagger.hpp"

namespace llmbt::parser {
namespace {
namespace fs = std::filesystem;

const std::string kModel = std::string(LLMBT_DATA) + "/models/parser";

// A fresh folder under the test's temporary directory.
fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("llmbt_model_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string header_file(const std::string& json, const std::string& data = "") {
  std::string out(8, '\0');
  const std::uint64_t n = json.size();
  std::memcpy(out.data(), &n, 8);
  return out + json + data;
}

ModelConfig tiny_config() {
  ModelConfig c;
  c.vocab_size = 30;
  c.hidden_size = 16;
  c.num_layers = 2;
  c.num_heads = 4;
  c.intermediate_size = 32;
  c.max_positions = 24;
  for (int i = 0; i <= static_cast<int>(Label::ILocation); ++i)
    c.labels.push_back(to_string(static_cast<Label>(i)));
  return c;
}

// Random tensors under BERT's names for `c`, with a zero token-type row (DistilBERT has none).
safetensors::Tensors bert_tensors(const ModelConfig& c, unsigned seed) {
  std::uint32_t state = seed;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / static_cast<float>(1u << 24) * 0.2f - 0.1f;
  };
  safetensors::Tensors t;
  auto add = [&](const std::string& name, std::vector<std::int64_t> shape, float fixed = NAN) {
    std::int64_t n = 1;
    for (auto d : shape) n *= d;
    safetensors::Tensor tensor{shape, std::vector<float>(static_cast<std::size_t>(n))};
    for (auto& v : tensor.data) v = std::isnan(fixed) ? next() : fixed;
    t[name] = tensor;
  };
  const std::int64_t h = c.hidden_size, f = c.intermediate_size;
  add("bert.embeddings.word_embeddings.weight", {c.vocab_size, h});
  add("bert.embeddings.position_embeddings.weight", {c.max_positions, h});
  add("bert.embeddings.token_type_embeddings.weight", {c.type_vocab_size, h}, 0.0f);
  add("bert.embeddings.LayerNorm.weight", {h});
  add("bert.embeddings.LayerNorm.bias", {h});
  for (int i = 0; i < c.num_layers; ++i) {
    const std::string p = "bert.encoder.layer." + std::to_string(i) + ".";
    for (const char* n : {"attention.self.query", "attention.self.key", "attention.self.value",
                          "attention.output.dense"}) {
      add(p + n + ".weight", {h, h});
      add(p + n + ".bias", {h});
    }
    add(p + "intermediate.dense.weight", {f, h});
    add(p + "intermediate.dense.bias", {f});
    add(p + "output.dense.weight", {h, f});
    add(p + "output.dense.bias", {h});
    for (const char* n : {"attention.output.LayerNorm", "output.LayerNorm"}) {
      add(p + n + ".weight", {h});
      add(p + n + ".bias", {h});
    }
  }
  add("classifier.weight", {static_cast<std::int64_t>(c.labels.size()), h});
  add("classifier.bias", {static_cast<std::int64_t>(c.labels.size())});
  return t;
}

// The same tensors under DistilBERT's names.
safetensors::Tensors as_distilbert(const safetensors::Tensors& bert, int layers) {
  std::vector<std::pair<std::string, std::string>> renames{
      {"bert.embeddings.", "distilbert.embeddings."}};
  for (int i = 0; i < layers; ++i) {
    const std::string b = "bert.encoder.layer." + std::to_string(i) + ".";
    const std::string d = "distilbert.transformer.layer." + std::to_string(i) + ".";
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"attention.self.query", "attention.q_lin"},
             {"attention.self.key", "attention.k_lin"},
             {"attention.self.value", "attention.v_lin"},
             {"attention.output.dense", "attention.out_lin"},
             {"attention.output.LayerNorm", "sa_layer_norm"},
             {"intermediate.dense", "ffn.lin1"},
             {"output.dense", "ffn.lin2"},
             {"output.LayerNorm", "output_layer_norm"}})
      renames.emplace_back(b + from + ".", d + to + ".");
  }
  safetensors::Tensors out;
  for (const auto& [name, t] : bert) {
    if (name.find("token_type") != std::string::npos) continue;
    std::string renamed = name;
    for (const auto& [from, to] : renames)
      if (renamed.rfind(from, 0) == 0) {
        renamed = to + renamed.substr(from.size());
        break;
      }
    out[renamed] = t;
  }
  return out;
}

void write_model(const fs::path& dir, const ModelConfig& c, const safetensors::Tensors& t,
                 const std::string& config_json) {
  write(dir / "config.json", config_json.empty() ? c.to_json() : config_json);
  safetensors::write_file((dir / "model.safetensors").string(), t);
}

TEST(Safetensors, RoundTripKeepsNamesShapesAndValues) {
  const fs::path dir = scratch("roundtrip");
  safetensors::Tensors t;
  t["a"] = {{2, 3}, {1, 2, 3, 4, 5, 6}};
  t["b.weight"] = {{1}, {-0.5f}};
  safetensors::write_file((dir / "x.safetensors").string(), t);
  const auto back = safetensors::read_file((dir / "x.safetensors").string());
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.at("a").shape, (std::vector<std::int64_t>{2, 3}));
  EXPECT_EQ(back.at("a").data, t["a"].data);
  EXPECT_EQ(back.at("b.weight").data, t["b.weight"].data);
}

TEST(Safetensors, HalfAndBfloat16AreWidenedToFloat) {
  const fs::path dir = scratch("half");
  // F16: 1.0 = 0x3c00, -2.0 = 0xc000, 2^-24 (smallest subnormal) = 0x0001; BF16: 1.5 = 0x3fc0.
  const std::uint16_t f16[] = {0x3c00, 0xc000, 0x0001};
  const std::uint16_t bf16[] = {0x3fc0};
  std::string data(reinterpret_cast<const char*>(f16), 6);
  data.append(reinterpret_cast<const char*>(bf16), 2);
  write(dir / "h.safetensors",
        header_file(R"({"h":{"dtype":"F16","shape":[3],"data_offsets":[0,6]},)"
                    R"("b":{"dtype":"BF16","shape":[1],"data_offsets":[6,8]},"__metadata__":{}})",
                    data));
  const auto t = safetensors::read_file((dir / "h.safetensors").string());
  EXPECT_EQ(t.at("h").data, (std::vector<float>{1.0f, -2.0f, std::ldexp(1.0f, -24)}));
  EXPECT_EQ(t.at("b").data, std::vector<float>{1.5f});
}

TEST(Safetensors, MalformedFilesAreInputErrorsThatSayWhy) {
  const fs::path dir = scratch("bad");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"abc", "shorter than"},
      {header_file("{}").substr(0, 8) + "", "header size"},  // header says 2 bytes, none follow
      {header_file("[1,2]"), "not a JSON object"},
      {header_file("{not json"), "not a JSON object"},
      {header_file(R"({"a":{"dtype":"I64","shape":[1],"data_offsets":[0,8]}})",
                   std::string(8, '\0')),
       "dtype I64"},
      {header_file(R"({"a":{"dtype":"F32","shape":[4],"data_offsets":[0,8]}})",
                   std::string(8, '\0')),
       "do not fit"},
      {header_file(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]}})"), "do not fit"},
      {header_file(R"({"a":{"shape":[1]}})"), "needs dtype"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path file = dir / ("bad" + std::to_string(i) + ".safetensors");
    write(file, cases[i].first);
    try {
      safetensors::read_file(file.string());
      ADD_FAILURE() << "case " << i << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), file.string());
      EXPECT_NE(std::string(e.what()).find(cases[i].second), std::string::npos)
          << "case " << i << ": " << e.what();
    }
  }
  EXPECT_THROW(safetensors::read_file((dir / "missing.safetensors").string()), InputError);
}

TEST(ModelConfig, BadConfigsNameTheProblem) {
  const fs::path dir = scratch("config");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"{\n \"vocab_size\": 10,\n oops\n}", "config.json:3: not valid JSON"},
      {R"({"vocab_size": 10, "hidden_size": 10, "num_hidden_layers": 1, "num_attention_heads": 3,
          "intermediate_size": 8, "max_position_embeddings": 8, "type_vocab_size": 2,
          "id2label": {"0": "O"}})",
       "not a multiple of the head count"},
      {R"({"vocab_size": 10, "hidden_size": 8, "num_hidden_layers": 1, "num_attention_heads": 2,
          "intermediate_size": 8, "max_position_embeddings": 8, "type_vocab_size": 2})",
       "missing id2label"},
      {R"({"vocab_size": -1})", "vocab_size must be an integer"},
      {R"({"model_type": "gpt2"})", "is not bert or distilbert"},
      {R"({"vocab_size": 10, "hidden_size": 8, "num_hidden_layers": 1, "num_attention_heads": 2,
          "intermediate_size": 8, "max_position_embeddings": 8, "type_vocab_size": 2,
          "hidden_act": "relu", "id2label": {"0": "O"}})",
       "activation 'relu'"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    write(dir / "config.json", cases[i].first);
    try {
      ModelConfig::read_file((dir / "config.json").string());
      ADD_FAILURE() << "case " << i << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(cases[i].second), std::string::npos)
          << "case " << i << ": " << e.what();
    }
  }
}

TEST(TokenClassifier, ShippedModelReproducesTorchLogits) {
  const TokenClassifier model = TokenClassifier::load(kModel);
  std::ifstream in(kModel + "/reference.json");
  const auto probes = nlohmann::json::parse(in);
  ASSERT_GE(probes.size(), 4u);
  for (const auto& probe : probes) {
    const std::vector<float> got = model.logits(probe["ids"].get<std::vector<int>>());
    const auto want = probe["logits"].get<std::vector<float>>();
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i)
      ASSERT_NEAR(got[i], want[i], 1e-4) << "logit " << i;
  }
}

TEST(TokenClassifier, DistilBertNamesLoadIntoTheSameForwardPass) {
  const ModelConfig c = tiny_config();
  const auto tensors = bert_tensors(c, 7);
  const fs::path bert = scratch("bert"), distil = scratch("distilbert");
  write_model(bert, c, tensors, "");
  nlohmann::json j = nlohmann::json::parse(c.to_json());
  nlohmann::json d = {{"model_type", "distilbert"}, {"vocab_size", c.vocab_size},
                      {"dim", c.hidden_size},       {"n_layers", c.num_layers},
                      {"n_heads", c.num_heads},     {"hidden_dim", c.intermediate_size},
                      {"activation", "gelu"},       {"max_position_embeddings", c.max_positions},
                      {"id2label", j["id2label"]}};
  write_model(distil, c, as_distilbert(tensors, c.num_layers), d.dump());
  const std::vector<int> ids{2, 7, 9, 11, 3};
  const auto a = TokenClassifier::load(bert.string()).logits(ids);
  const auto b = TokenClassifier::load(distil.string()).logits(ids);
  ASSERT_EQ(a.size(), ids.size() * c.labels.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_FLOAT_EQ(a[i], b[i]);
  // And the pass is not trivially constant: different pieces, different scores.
  EXPECT_NE(a[0], a[c.labels.size()]);
}

TEST(TokenClassifier, MissingOrMisshapenTensorsAreInputErrors) {
  const ModelConfig c = tiny_config();
  auto tensors = bert_tensors(c, 1);
  const fs::path dir = scratch("misshapen");
  tensors.erase("bert.encoder.layer.1.output.dense.bias");
  write_model(dir, c, tensors, "");
  EXPECT_THROW(
      {
        try {
          TokenClassifier::load(dir.string());
        } catch (const InputError& e) {
          EXPECT_NE(
              std::string(e.what()).find("missing tensor 'bert.encoder.layer.1.output.dense.bias'"),
              std::string::npos);
          throw;
        }
      },
      InputError);
  tensors = bert_tensors(c, 1);
  tensors["classifier.weight"].shape = {4, 32};
  write_model(dir, c, tensors, "");
  try {
    TokenClassifier::load(dir.string());
    ADD_FAILURE() << "accepted a misshapen classifier";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has shape [4, 32], expected [8, 16]"), std::string::npos)
        << e.what();
  }
}

TEST(TokenClassifier, RandomWeightsAreSeededAndInputsChecked) {
  const ModelConfig c = tiny_config();
  const auto a = TokenClassifier::random(c, 3).logits({2, 5, 3});
  EXPECT_EQ(a, TokenClassifier::random(c, 3).logits({2, 5, 3}));
  EXPECT_NE(a, TokenClassifier::random(c, 4).logits({2, 5, 3}));
  const auto model = TokenClassifier::random(c, 3);
  EXPECT_THROW(model.logits({}), std::invalid_argument);
  EXPECT_THROW(model.logits({2, 30, 3}), std::invalid_argument);
  EXPECT_THROW(model.logits(std::vector<int>(25, 4)), std::invalid_argument);
}

TEST(TokenClassifier, SaveThenLoadGivesTheSameLogits) {
  const auto model = TokenClassifier::random(tiny_config(), 5);
  const fs::path dir = scratch("save");
  model.save(dir.string());
  const auto back = TokenClassifier::load(dir.string());
  EXPECT_EQ(back.config().labels, tiny_config().labels);
  const std::vector<int> ids{2, 8, 13, 21, 3};
  const auto a = model.logits(ids), b = back.logits(ids);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-6);
}

TEST(Tagger, EveryWordGetsALabelEvenOnLinesLongerThanTheModel) {
  const Tagger tagger = Tagger::load(kModel);
  std::string long_line;
  for (int i = 0; i < 150; ++i) long_line += "pick up the red ball and ";
  const std::string text =
      "1. Pick up the red ball.\n\n" + long_line + ".\n" + std::string(400, 'x') + " done";
  const TaggedText t = tagger.tag(text);
  ASSERT_EQ(t.words.size(), t.labels.size());
  ASSERT_EQ(t.words.size(), t.lines.size());
  EXPECT_EQ(t.words.size(), 8u + 150u * 6u + 1u + 2u);
  EXPECT_EQ(t.lines.front(), 1);
  EXPECT_EQ(t.lines.back(), 4);
  EXPECT_EQ(t.labels[2], Label::BAction);  // "Pick"
  EXPECT_EQ(t.labels[5], Label::BTarget);  // "red"
  EXPECT_EQ(t.labels[6], Label::ITarget);  // "ball"
}

TEST(Tagger, AParagraphWrappedMidSentenceIsOneLine) {
  const Tagger tagger = Tagger::load(kModel);
  // The second line opens in lower case after a line that ends no sentence: it continues it.
  const TaggedText wrapped =
      tagger.tag("The robot will grab the red ball and put it\ndown on layer 2.");
  ASSERT_FALSE(wrapped.lines.empty());
  EXPECT_EQ(wrapped.lines.back(), 1);
  // A full stop, or a next line in upper case (a list item), ends the line as written.
  EXPECT_EQ(tagger.tag("Grab the red ball.\nthen put it down.").lines.back(), 2);
  EXPECT_EQ(tagger.tag("1. Grab the red ball\n2. Put it on layer 2").lines.back(), 2);
  // So does a next line that opens a list item in lower case.
  EXPECT_EQ(tagger.tag("step 1 - grab the red ball\nstep 2 - put it on layer 2").lines.back(), 2);
}

TEST(Tagger, ClassesThatAreNotParserLabelsAreRefusedAtLoad) {
  ModelConfig c = tiny_config();
  c.labels[3] = "B-PER";
  const fs::path dir = scratch("labels");
  write_model(dir, c, bert_tensors(c, 2), "");
  std::ofstream(dir / "vocab.txt") << "[PAD]\n[UNK]\n[CLS]\n[SEP]\n[MASK]\n";
  try {
    Tagger::load(dir.string());
    ADD_FAILURE() << "accepted B-PER";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("class 'B-PER'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace llmbt::parser
