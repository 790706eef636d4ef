// The forward pass of a BERT-style token classifier, in Eigen. Shapes follow Hugging Face:
// a Linear weight is [out, in] and y = x W^T + b; LayerNorm comes after each residual sum.
#include "llmbt/parser/model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <unsupported/Eigen/SpecialFunctions>

#include "../common/read_file.hpp"
#include "llmbt/error.hpp"
#include "llmbt/parser/corpus.hpp"
#include "safetensors.hpp"

namespace llmbt::parser {
namespace {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Row = Eigen::RowVectorXf;

struct Linear {
  // [in, out], column-major: the stored row-major [out, in] weight as it is, which Eigen's
  // product packs fastest.
  Eigen::MatrixXf weight_t;
  Row bias;
  Matrix operator()(const Matrix& x) const { return (x * weight_t).rowwise() + bias; }
};

struct Norm {
  Row gain, bias;
  float eps = 1e-12f;
  void operator()(Matrix& x) const {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      auto row = x.row(i);
      const float mean = row.mean();
      const float var = (row.array() - mean).square().mean();
      row = ((row.array() - mean) / std::sqrt(var + eps)).matrix().cwiseProduct(gain) + bias;
    }
  }
};

struct Block {
  Linear query, key, value, attention_out;
  Norm attention_norm;
  Linear ffn_in, ffn_out;
  Norm ffn_norm;
};

// The integer at `key` (or its DistilBERT name), required and within [low, high].
int config_int(const nlohmann::json& j, const std::string& path,
               std::initializer_list<const char*> keys, int low, int high) {
  for (const char* key : keys) {
    if (!j.contains(key)) continue;
    if (!j[key].is_number_integer() || j[key].get<long>() < low || j[key].get<long>() > high)
      throw InputError(path, 0,
                       std::string(key) + " must be an integer in [" + std::to_string(low) + ", " +
                           std::to_string(high) + "]");
    return j[key].get<int>();
  }
  throw InputError(path, 0, std::string("missing ") + *keys.begin());
}

}  // namespace

ModelConfig ModelConfig::read_file(const std::string& path) {
  const std::string text = detail::read_text_file(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const auto upto = std::min<std::size_t>(e.byte, text.size());
    const int line = 1 + static_cast<int>(std::count(text.begin(),
                                                     text.begin() + static_cast<long>(upto), '\n'));
    throw InputError(path, line, "not valid JSON");
  }
  if (!j.is_object()) throw InputError(path, 1, "expected a JSON object");
  ModelConfig c;
  c.model_type = j.value("model_type", "bert");
  if (c.model_type != "bert" && c.model_type != "distilbert")
    throw InputError(path, 0, "model_type '" + c.model_type + "' is not bert or distilbert");
  c.vocab_size = config_int(j, path, {"vocab_size"}, 1, 1'000'000);
  c.hidden_size = config_int(j, path, {"hidden_size", "dim"}, 1, 16384);
  c.num_layers = config_int(j, path, {"num_hidden_layers", "n_layers"}, 1, 128);
  c.num_heads = config_int(j, path, {"num_attention_heads", "n_heads"}, 1, 256);
  c.intermediate_size = config_int(j, path, {"intermediate_size", "hidden_dim"}, 1, 65536);
  c.max_positions = config_int(j, path, {"max_position_embeddings"}, 3, 65536);
  c.type_vocab_size =
      c.model_type == "bert" ? config_int(j, path, {"type_vocab_size"}, 1, 1024) : 0;
  if (c.hidden_size % c.num_heads != 0)
    throw InputError(path, 0,
                     "hidden size " + std::to_string(c.hidden_size) +
                         " is not a multiple of the head count " + std::to_string(c.num_heads));
  const std::string act = j.value("hidden_act", j.value("activation", "gelu"));
  if (act != "gelu") throw InputError(path, 0, "activation '" + act + "' is not gelu");
  if (j.contains("layer_norm_eps")) {
    if (!j["layer_norm_eps"].is_number() || j["layer_norm_eps"].get<double>() <= 0)
      throw InputError(path, 0, "layer_norm_eps must be a positive number");
    c.layer_norm_eps = j["layer_norm_eps"].get<float>();
  }
  if (!j.contains("id2label") || !j["id2label"].is_object() || j["id2label"].empty())
    throw InputError(path, 0, "missing id2label (the classes of the token classifier)");
  const auto& names = j["id2label"];
  for (std::size_t id = 0; id < names.size(); ++id) {
    const std::string key = std::to_string(id);
    if (!names.contains(key) || !names[key].is_string())
      throw InputError(path, 0,
                       "id2label lacks class " + key + " (ids must be 0.." +
                           std::to_string(names.size() - 1) + ")");
    c.labels.push_back(names[key]);
  }
  return c;
}

std::string ModelConfig::to_json() const {
  nlohmann::ordered_json j;
  j["architectures"] = {"BertForTokenClassification"};
  j["model_type"] = "bert";
  j["vocab_size"] = vocab_size;
  j["hidden_size"] = hidden_size;
  j["num_hidden_layers"] = num_layers;
  j["num_attention_heads"] = num_heads;
  j["intermediate_size"] = intermediate_size;
  j["hidden_act"] = "gelu";
  j["max_position_embeddings"] = max_positions;
  j["type_vocab_size"] = type_vocab_size;
  j["layer_norm_eps"] = layer_norm_eps;
  j["id2label"] = nlohmann::ordered_json::object();
  j["label2id"] = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < labels.size(); ++i) {
    j["id2label"][std::to_string(i)] = labels[i];
    j["label2id"][labels[i]] = i;
  }
  return j.dump(2) + "\n";
}

struct TokenClassifier::Weights {
  ModelConfig config;
  Matrix word, position;
  Row token_type;  // row 0 of BERT's token-type table; zero for DistilBERT
  Norm embedding_norm;
  std::vector<Block> blocks;
  Linear classifier;
};

namespace {

// Looks tensors up under BERT's or DistilBERT's names and checks their shapes.
class TensorSource {
 public:
  TensorSource(safetensors::Tensors tensors, std::string path)
      : tensors_(std::move(tensors)), path_(std::move(path)) {}

  Matrix matrix(const std::vector<std::string>& names, std::int64_t rows, std::int64_t cols) {
    const auto& t = find(names, {rows, cols});
    return Eigen::Map<const Matrix>(t.data.data(), rows, cols);
  }
  Row row(const std::vector<std::string>& names, std::int64_t size) {
    const auto& t = find(names, {size});
    return Eigen::Map<const Row>(t.data.data(), size);
  }
  Linear linear(const std::string& name, std::int64_t in, std::int64_t out) {
    return {matrix({name + ".weight"}, out, in).transpose(), row({name + ".bias"}, out)};
  }
  Norm norm(const std::string& name, std::int64_t size, float eps) {
    return {row({name + ".weight", name + ".gamma"}, size),
            row({name + ".bias", name + ".beta"}, size), eps};
  }

 private:
  const safetensors::Tensor& find(const std::vector<std::string>& names,
                                  const std::vector<std::int64_t>& shape) {
    for (const auto& name : names) {
      auto it = tensors_.find(name);
      if (it == tensors_.end()) continue;
      if (it->second.shape != shape) {
        std::string want, got;
        for (auto d : shape) want += (want.empty() ? "" : ", ") + std::to_string(d);
        for (auto d : it->second.shape) got += (got.empty() ? "" : ", ") + std::to_string(d);
        throw InputError(path_, 0,
                         "tensor '" + name + "' has shape [" + got + "], expected [" + want + "]");
      }
      return it->second;
    }
    throw InputError(path_, 0, "missing tensor '" + names.front() + "'");
  }

  safetensors::Tensors tensors_;
  std::string path_;
};

// GELU with the exact erf, as torch's default: Eigen's vectorised erf (std::erf per element
// was half the time of a sentence).
Matrix gelu(const Matrix& x) {
  return (0.5f * x.array() * (1.0f + (x.array() * 0.70710678f).erf())).matrix();
}

void softmax_rows(Matrix& x) {
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    auto row = x.row(i);
    row = (row.array() - row.maxCoeff()).exp().matrix();
    row /= row.sum();
  }
}

}  // namespace

TokenClassifier::TokenClassifier(std::unique_ptr<Weights> weights) : weights_(std::move(weights)) {}
TokenClassifier::TokenClassifier(TokenClassifier&&) noexcept = default;
TokenClassifier& TokenClassifier::operator=(TokenClassifier&&) noexcept = default;
TokenClassifier::~TokenClassifier() = default;

const ModelConfig& TokenClassifier::config() const { return weights_->config; }

TokenClassifier TokenClassifier::load(const std::string& dir) {
  auto w = std::make_unique<Weights>();
  w->config = ModelConfig::read_file(dir + "/config.json");
  const ModelConfig& c = w->config;
  const std::string path = dir + "/model.safetensors";
  TensorSource src(safetensors::read_file(path), path);
  const bool bert = c.model_type == "bert";
  const std::string base = bert ? "bert." : "distilbert.";
  const std::int64_t h = c.hidden_size, f = c.intermediate_size;
  w->word = src.matrix({base + "embeddings.word_embeddings.weight"}, c.vocab_size, h);
  w->position = src.matrix({base + "embeddings.position_embeddings.weight"}, c.max_positions, h);
  w->token_type =
      bert
          ? Row(src.matrix({base + "embeddings.token_type_embeddings.weight"}, c.type_vocab_size, h)
                    .row(0))
          : Row::Zero(h);
  w->embedding_norm = src.norm(base + "embeddings.LayerNorm", h, c.layer_norm_eps);
  for (int i = 0; i < c.num_layers; ++i) {
    const float eps = c.layer_norm_eps;
    if (bert) {
      const std::string p = base + "encoder.layer." + std::to_string(i) + ".";
      w->blocks.push_back(
          {src.linear(p + "attention.self.query", h, h), src.linear(p + "attention.self.key", h, h),
           src.linear(p + "attention.self.value", h, h),
           src.linear(p + "attention.output.dense", h, h),
           src.norm(p + "attention.output.LayerNorm", h, eps),
           src.linear(p + "intermediate.dense", h, f), src.linear(p + "output.dense", f, h),
           src.norm(p + "output.LayerNorm", h, eps)});
    } else {
      const std::string p = base + "transformer.layer." + std::to_string(i) + ".";
      w->blocks.push_back(
          {src.linear(p + "attention.q_lin", h, h), src.linear(p + "attention.k_lin", h, h),
           src.linear(p + "attention.v_lin", h, h), src.linear(p + "attention.out_lin", h, h),
           src.norm(p + "sa_layer_norm", h, eps), src.linear(p + "ffn.lin1", h, f),
           src.linear(p + "ffn.lin2", f, h), src.norm(p + "output_layer_norm", h, eps)});
    }
  }
  w->classifier = src.linear("classifier", h, static_cast<std::int64_t>(c.labels.size()));
  return TokenClassifier(std::move(w));
}

TokenClassifier TokenClassifier::random(const ModelConfig& config, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::normal_distribution<float> normal(0.0f, 0.02f);
  auto draw = [&](Eigen::Index rows, Eigen::Index cols) {
    return Matrix(Matrix::NullaryExpr(rows, cols, [&] { return normal(engine); }));
  };
  auto linear = [&](int in, int out) { return Linear{draw(in, out), Row::Zero(out)}; };
  auto norm = [&](int size) {
    return Norm{Row::Ones(size), Row::Zero(size), config.layer_norm_eps};
  };
  auto w = std::make_unique<Weights>();
  w->config = config;
  const int h = config.hidden_size, f = config.intermediate_size;
  w->word = draw(config.vocab_size, h);
  w->position = draw(config.max_positions, h);
  w->token_type = draw(1, h).row(0);
  w->embedding_norm = norm(h);
  for (int i = 0; i < config.num_layers; ++i)
    w->blocks.push_back({linear(h, h), linear(h, h), linear(h, h), linear(h, h), norm(h),
                         linear(h, f), linear(f, h), norm(h)});
  w->classifier = linear(h, static_cast<int>(config.labels.size()));
  return TokenClassifier(std::move(w));
}

void TokenClassifier::save(const std::string& dir) const {
  const Weights& w = *weights_;
  const ModelConfig& c = w.config;
  safetensors::Tensors t;
  auto put = [&](const std::string& name, const Matrix& m) {
    t[name] = {{m.rows(), m.cols()}, std::vector<float>(m.data(), m.data() + m.size())};
  };
  auto put_row = [&](const std::string& name, const Row& r) {
    t[name] = {{r.size()}, std::vector<float>(r.data(), r.data() + r.size())};
  };
  auto put_linear = [&](const std::string& name, const Linear& l) {
    put(name + ".weight", l.weight_t.transpose());
    put_row(name + ".bias", l.bias);
  };
  auto put_norm = [&](const std::string& name, const Norm& n) {
    put_row(name + ".weight", n.gain);
    put_row(name + ".bias", n.bias);
  };
  put("bert.embeddings.word_embeddings.weight", w.word);
  put("bert.embeddings.position_embeddings.weight", w.position);
  Matrix types = Matrix::Zero(std::max(1, c.type_vocab_size), c.hidden_size);
  types.row(0) = w.token_type;
  put("bert.embeddings.token_type_embeddings.weight", types);
  put_norm("bert.embeddings.LayerNorm", w.embedding_norm);
  for (std::size_t i = 0; i < w.blocks.size(); ++i) {
    const Block& b = w.blocks[i];
    const std::string p = "bert.encoder.layer." + std::to_string(i) + ".";
    put_linear(p + "attention.self.query", b.query);
    put_linear(p + "attention.self.key", b.key);
    put_linear(p + "attention.self.value", b.value);
    put_linear(p + "attention.output.dense", b.attention_out);
    put_norm(p + "attention.output.LayerNorm", b.attention_norm);
    put_linear(p + "intermediate.dense", b.ffn_in);
    put_linear(p + "output.dense", b.ffn_out);
    put_norm(p + "output.LayerNorm", b.ffn_norm);
  }
  put_linear("classifier", w.classifier);
  safetensors::write_file(dir + "/model.safetensors", t);
  ModelConfig bert = c;
  bert.model_type = "bert";
  bert.type_vocab_size = std::max(1, c.type_vocab_size);
  std::ofstream out(dir + "/config.json", std::ios::binary);
  out << bert.to_json();
  if (!out) throw std::runtime_error("cannot write " + dir + "/config.json");
}

std::vector<float> TokenClassifier::logits(const std::vector<int>& ids) const {
  const Weights& w = *weights_;
  const ModelConfig& c = w.config;
  const auto n = static_cast<Eigen::Index>(ids.size());
  if (n == 0 || n > c.max_positions)
    throw std::invalid_argument("logits: " + std::to_string(n) + " pieces, expected 1.." +
                                std::to_string(c.max_positions));
  Matrix x(n, c.hidden_size);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int id = ids[static_cast<std::size_t>(i)];
    if (id < 0 || id >= c.vocab_size)
      throw std::invalid_argument("logits: piece id " + std::to_string(id) +
                                  " outside the vocabulary");
    x.row(i) = w.word.row(id) + w.position.row(i) + w.token_type;
  }
  w.embedding_norm(x);

  const Eigen::Index d = c.hidden_size / c.num_heads;
  const float scale = 1.0f / std::sqrt(static_cast<float>(d));
  Matrix context(n, c.hidden_size);
  for (const Block& b : w.blocks) {
    const Matrix q = b.query(x) * scale, k = b.key(x), v = b.value(x);
    for (int head = 0; head < c.num_heads; ++head) {
      Matrix scores = q.middleCols(head * d, d) * k.middleCols(head * d, d).transpose();
      softmax_rows(scores);
      context.middleCols(head * d, d) = scores * v.middleCols(head * d, d);
    }
    x += b.attention_out(context);
    b.attention_norm(x);
    x += b.ffn_out(gelu(b.ffn_in(x)));
    b.ffn_norm(x);
  }
  const Matrix scores = w.classifier(x);
  return {scores.data(), scores.data() + scores.size()};
}

}  // namespace llmbt::parser
