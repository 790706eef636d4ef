#pragma once
// The parser's token classifier: a BERT-style encoder (embeddings, post-LayerNorm
// self-attention blocks, a linear head) run as a plain C++ forward pass (Eigen), so using a
// model needs no libtorch. It loads the model llmbt trains (data/models/parser/) and Hugging
// Face BERT or DistilBERT token-classification checkpoints: a directory with config.json,
// model.safetensors and vocab.txt.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace llmbt::parser {

struct ModelConfig {
  std::string model_type = "bert";  // "bert" or "distilbert" (the tensor names differ)
  int vocab_size = 0;
  int hidden_size = 128;
  int num_layers = 2;
  int num_heads = 4;
  int intermediate_size = 512;
  int max_positions = 128;
  int type_vocab_size = 2;  ///< bert only: row 0 is added to every piece
  float layer_norm_eps = 1e-12f;
  std::vector<std::string> labels;  ///< by class id: "O", "B-Action", ...

  /// Hugging Face's config.json keys (BERT's or DistilBERT's). Throws InputError(path, line,
  /// reason) for a missing or bad value.
  static ModelConfig read_file(const std::string& path);
  /// config.json as Hugging Face writes it for BertForTokenClassification.
  std::string to_json() const;
};

class TokenClassifier {
 public:
  /// Reads dir/config.json and dir/model.safetensors; throws InputError for a missing file,
  /// a missing tensor or one of the wrong shape.
  static TokenClassifier load(const std::string& dir);
  /// Weights drawn N(0, 0.02) as BERT initialises them, for benchmarks and tests.
  static TokenClassifier random(const ModelConfig& config, std::uint64_t seed);

  TokenClassifier(TokenClassifier&&) noexcept;
  TokenClassifier& operator=(TokenClassifier&&) noexcept;
  ~TokenClassifier();

  /// Writes dir/config.json and dir/model.safetensors (BERT's names, F32); the folder must
  /// exist. Throws std::runtime_error when a file cannot be written.
  void save(const std::string& dir) const;

  const ModelConfig& config() const;
  /// Class scores for one sequence of piece ids (with its [CLS] and [SEP]), row-major: piece i,
  /// class c at [i * labels + c]. Throws std::invalid_argument for an empty sequence, one
  /// longer than max_positions, or an id outside the vocabulary.
  std::vector<float> logits(const std::vector<int>& ids) const;

 private:
  struct Weights;
  explicit TokenClassifier(std::unique_ptr<Weights> weights);
  std::unique_ptr<Weights> weights_;
};

}  // namespace llmbt::parser
