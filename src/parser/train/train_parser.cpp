// llmbt-train-parser: trains the parser's BERT-style token classifier from scratch with
// libtorch on the generated corpus, and writes a model directory the Eigen runtime loads:
// config.json, model.safetensors (Hugging Face BERT tensor names), vocab.txt, reference.json
// (torch's logits on probe lines: the runtime must reproduce them) and training.json.
//
// Torch stays in this program; the llmbt library and command line never link it. The program
// checks its own export: it loads the written model with the Eigen forward pass and fails when
// the logits differ from torch's.
#include <torch/torch.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "../safetensors.hpp"
#include "llmbt/error.hpp"
#include "llmbt/parser/corpus.hpp"
#include "llmbt/parser/model.hpp"
#include "llmbt/parser/wordpiece.hpp"

namespace {

using llmbt::parser::Example;
using llmbt::parser::Label;

struct Options {
  std::string data_dir = "data";
  std::string out_dir = "data/models/parser";
  std::uint64_t seed = 1;
  int train = 6000, dev = 300, test = 300;
  int epochs = 3, batch = 32, threads = 2;
  double lr = 2e-3, warmup = 0.06, weight_decay = 0.01, dropout = 0.1;
  double unk_rate = 0.03;  // share of training pieces shown as [UNK]: words the corpus lacks
  int vocab_size = 3000, min_frequency = 2;
  llmbt::parser::ModelConfig model;
};

// One line of an answer, encoded: piece ids and one label per piece (-100 off word starts).
struct Line {
  std::vector<int> ids;
  std::vector<int> labels;
};

std::vector<Line> encode_lines(const std::vector<Example>& examples,
                               const llmbt::parser::WordPiece& wp, int max_positions) {
  std::vector<Line> out;
  for (const Example& e : examples) {
    for (std::size_t first = 0; first < e.words.size();) {
      std::size_t last = first;
      while (last < e.words.size() && e.lines[last] == e.lines[first]) ++last;
      const std::vector<std::string> words(e.words.begin() + static_cast<long>(first),
                                           e.words.begin() + static_cast<long>(last));
      std::vector<int> word_labels;
      for (std::size_t i = first; i < last; ++i)
        word_labels.push_back(static_cast<int>(e.labels[i]));
      const auto encoding = wp.encode_words(words);
      if (static_cast<int>(encoding.ids.size()) <= max_positions)
        out.push_back({encoding.ids, llmbt::parser::align_labels(encoding, word_labels)});
      first = last;
    }
  }
  return out;
}

// The encoder, with each tensor registered under its Hugging Face BERT name for the export.
class BertTagger : public torch::nn::Module {
 public:
  BertTagger(const llmbt::parser::ModelConfig& c, double dropout) : c_(c), dropout_(dropout) {
    const int h = c.hidden_size;
    word_ = add("bert.embeddings.word_embeddings", torch::nn::Embedding(c.vocab_size, h));
    position_ =
        add("bert.embeddings.position_embeddings", torch::nn::Embedding(c.max_positions, h));
    token_type_ =
        add("bert.embeddings.token_type_embeddings", torch::nn::Embedding(c.type_vocab_size, h));
    embedding_norm_ = norm("bert.embeddings.LayerNorm");
    for (int i = 0; i < c.num_layers; ++i) {
      const std::string p = "bert.encoder.layer." + std::to_string(i) + ".";
      blocks_.push_back(
          {linear(p + "attention.self.query", h, h), linear(p + "attention.self.key", h, h),
           linear(p + "attention.self.value", h, h), linear(p + "attention.output.dense", h, h),
           norm(p + "attention.output.LayerNorm"),
           linear(p + "intermediate.dense", h, c.intermediate_size),
           linear(p + "output.dense", c.intermediate_size, h), norm(p + "output.LayerNorm")});
    }
    classifier_ = linear("classifier", h, static_cast<int>(c.labels.size()));
    for (auto& [name, t] : named_tensors_) {
      torch::NoGradGuard no_grad;
      if (name.ends_with("LayerNorm.weight"))
        t.fill_(1.0);
      else if (name.ends_with(".bias"))
        t.zero_();
      else
        t.normal_(0.0, 0.02);
    }
  }

  // ids [B, T], mask [B, T] (1 for a piece, 0 for padding) -> logits [B, T, labels]
  torch::Tensor forward(const torch::Tensor& ids, const torch::Tensor& mask) {
    const auto batch = ids.size(0), length = ids.size(1);
    const int h = c_.hidden_size, heads = c_.num_heads, d = h / heads;
    auto positions = torch::arange(length, torch::kLong).unsqueeze(0);
    auto x = word_(ids) + position_(positions) + token_type_(torch::zeros_like(ids));
    x = drop(embedding_norm_(x));
    const auto key_mask = ((1 - mask.to(torch::kFloat)) * -10000.0).view({batch, 1, 1, length});
    for (auto& b : blocks_) {
      auto split = [&](const torch::Tensor& t) {
        return t.view({batch, length, heads, d}).transpose(1, 2);
      };
      auto q = split(b.query(x)), k = split(b.key(x)), v = split(b.value(x));
      auto p = torch::softmax(q.matmul(k.transpose(-2, -1)) / std::sqrt(double(d)) + key_mask, -1);
      auto context = drop(p).matmul(v).transpose(1, 2).contiguous().view({batch, length, h});
      x = b.attention_norm(x + drop(b.attention_out(context)));
      x = b.ffn_norm(x + drop(b.ffn_out(torch::gelu(b.ffn_in(x)))));
    }
    return classifier_(x);
  }

  // Name -> tensor, in Hugging Face BERT names.
  const std::vector<std::pair<std::string, torch::Tensor>>& tensors() const {
    return named_tensors_;
  }

 private:
  struct Block {
    torch::nn::Linear query, key, value, attention_out;
    torch::nn::LayerNorm attention_norm;
    torch::nn::Linear ffn_in, ffn_out;
    torch::nn::LayerNorm ffn_norm;
  };

  // torch names may not hold dots: register under an underscored name, export the dotted one.
  template <class M>
  M add(const std::string& name, M module) {
    std::string flat = name;
    std::replace(flat.begin(), flat.end(), '.', '_');
    register_module(flat, module);
    for (const auto& item : module->named_parameters())
      named_tensors_.emplace_back(name + "." + item.key(), item.value());
    return module;
  }
  torch::nn::Linear linear(const std::string& name, int in, int out) {
    return add(name, torch::nn::Linear(in, out));
  }
  torch::nn::LayerNorm norm(const std::string& name) {
    return add(name, torch::nn::LayerNorm(
                         torch::nn::LayerNormOptions({c_.hidden_size}).eps(c_.layer_norm_eps)));
  }
  torch::Tensor drop(const torch::Tensor& x) { return torch::dropout(x, dropout_, is_training()); }

  llmbt::parser::ModelConfig c_;
  double dropout_;
  torch::nn::Embedding word_{nullptr}, position_{nullptr}, token_type_{nullptr};
  torch::nn::LayerNorm embedding_norm_{nullptr};
  std::vector<Block> blocks_;
  torch::nn::Linear classifier_{nullptr};
  std::vector<std::pair<std::string, torch::Tensor>> named_tensors_;
};

// A padded batch of lines.
std::pair<torch::Tensor, torch::Tensor> pad(const std::vector<const Line*>& lines,
                                            torch::Tensor* labels) {
  std::size_t length = 0;
  for (const Line* l : lines) length = std::max(length, l->ids.size());
  const auto b = static_cast<long>(lines.size()), t = static_cast<long>(length);
  auto ids = torch::zeros({b, t}, torch::kLong), mask = torch::zeros({b, t}, torch::kLong);
  if (labels) *labels = torch::full({b, t}, -100, torch::kLong);
  for (long i = 0; i < b; ++i)
    for (std::size_t j = 0; j < lines[static_cast<std::size_t>(i)]->ids.size(); ++j) {
      ids[i][static_cast<long>(j)] = lines[static_cast<std::size_t>(i)]->ids[j];
      mask[i][static_cast<long>(j)] = 1;
      if (labels)
        (*labels)[i][static_cast<long>(j)] = lines[static_cast<std::size_t>(i)]->labels[j];
    }
  return {ids, mask};
}

// Micro-averaged F1 over word labels other than O, and the accuracy of all word labels.
std::pair<double, double> evaluate(BertTagger& model, const std::vector<Line>& lines,
                                   int n_labels) {
  torch::NoGradGuard no_grad;
  model.eval();
  long tp = 0, fp = 0, fn = 0, right = 0, total = 0;
  for (std::size_t first = 0; first < lines.size(); first += 64) {
    std::vector<const Line*> batch;
    for (std::size_t i = first; i < std::min(first + 64, lines.size()); ++i)
      batch.push_back(&lines[i]);
    torch::Tensor gold;
    auto [ids, mask] = pad(batch, &gold);
    auto predicted = model.forward(ids, mask).view({-1, n_labels}).argmax(-1);
    auto g = gold.view({-1});
    auto valid = g.ne(-100);
    auto p = predicted.masked_select(valid), y = g.masked_select(valid);
    right += p.eq(y).sum().item<long>();
    total += y.size(0);
    tp += (p.eq(y) & y.ne(0)).sum().item<long>();
    fp += (p.ne(y) & p.ne(0)).sum().item<long>();
    fn += (p.ne(y) & y.ne(0)).sum().item<long>();
  }
  model.train();
  const double f1 = tp == 0 ? 0.0 : 2.0 * tp / (2.0 * tp + fp + fn);
  return {f1, total == 0 ? 0.0 : double(right) / double(total)};
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

int train(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  torch::manual_seed(o.seed);
  torch::set_num_threads(o.threads);

  const llmbt::parser::CorpusGenerator generator(o.data_dir + "/parser/corpus.yaml", o.data_dir);
  const llmbt::parser::Corpus corpus = generator.generate({o.seed, o.train, o.dev, o.test});
  std::vector<std::string> words;
  for (const Example& e : corpus.train) words.insert(words.end(), e.words.begin(), e.words.end());
  llmbt::parser::Vocab vocab = llmbt::parser::build_vocab(words, {o.min_frequency, o.vocab_size});
  const llmbt::parser::WordPiece wp(vocab);

  llmbt::parser::ModelConfig config = o.model;
  config.vocab_size = vocab.size();
  for (int i = 0; i <= static_cast<int>(Label::ILocation); ++i)
    config.labels.push_back(llmbt::parser::to_string(static_cast<Label>(i)));
  const int n_labels = static_cast<int>(config.labels.size());

  const std::vector<Line> train_lines = encode_lines(corpus.train, wp, config.max_positions);
  const std::vector<Line> dev_lines = encode_lines(corpus.dev, wp, config.max_positions);
  std::cout << "corpus: " << corpus.train.size() << " answers (" << train_lines.size()
            << " lines) to train, " << dev_lines.size() << " dev lines; vocabulary " << vocab.size()
            << " pieces\n";

  BertTagger model(config, o.dropout);
  const int unk_id = vocab.id(llmbt::parser::kUnk), cls = vocab.id(llmbt::parser::kCls),
            sep = vocab.id(llmbt::parser::kSep);
  torch::optim::AdamW optimizer(model.parameters(),
                                torch::optim::AdamWOptions(o.lr).weight_decay(o.weight_decay));
  const long steps_per_epoch = (static_cast<long>(train_lines.size()) + o.batch - 1) / o.batch;
  const long total_steps = steps_per_epoch * o.epochs;
  const long warmup_steps = std::max(1L, static_cast<long>(o.warmup * double(total_steps)));
  std::mt19937_64 shuffle_engine(o.seed);
  std::vector<std::size_t> order(train_lines.size());
  std::iota(order.begin(), order.end(), 0);
  nlohmann::ordered_json log = nlohmann::ordered_json::array();
  long step = 0;
  for (int epoch = 1; epoch <= o.epochs; ++epoch) {
    // Fisher-Yates with our own draws: std::shuffle's result differs between libraries.
    for (std::size_t i = order.size(); i > 1; --i)
      std::swap(order[i - 1], order[shuffle_engine() % i]);
    double loss_sum = 0;
    for (long s = 0; s < steps_per_epoch; ++s, ++step) {
      std::vector<const Line*> batch;
      for (long i = s * o.batch; i < std::min<long>((s + 1) * o.batch, long(order.size())); ++i)
        batch.push_back(&train_lines[order[static_cast<std::size_t>(i)]]);
      const double lr = o.lr * (step < warmup_steps ? double(step + 1) / double(warmup_steps)
                                                    : double(total_steps - step) /
                                                          double(total_steps - warmup_steps));
      for (auto& group : optimizer.param_groups())
        static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
      torch::Tensor gold;
      auto [ids, mask] = pad(batch, &gold);
      // Pieces seen as [UNK] (labels kept), so that unknown words do not throw the tagger.
      const auto unk =
          torch::rand(ids.sizes()).lt(o.unk_rate) & mask.eq(1) & ids.ne(cls) & ids.ne(sep);
      ids.masked_fill_(unk, unk_id);
      auto loss = torch::nn::functional::cross_entropy(
          model.forward(ids, mask).view({-1, n_labels}), gold.view({-1}),
          torch::nn::functional::CrossEntropyFuncOptions().ignore_index(-100));
      optimizer.zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(model.parameters(), 1.0);
      optimizer.step();
      loss_sum += loss.item<double>();
    }
    const auto [f1, accuracy] = evaluate(model, dev_lines, n_labels);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("epoch %d: loss %.4f, dev keyword F1 %.4f, dev label accuracy %.4f (%.0f s)\n",
                epoch, loss_sum / double(steps_per_epoch), f1, accuracy, seconds);
    std::fflush(stdout);
    log.push_back({{"epoch", epoch},
                   {"loss", loss_sum / double(steps_per_epoch)},
                   {"dev_f1", f1},
                   {"dev_accuracy", accuracy},
                   {"seconds", seconds}});
  }
  model.eval();

  // Export.
  const std::filesystem::path out(o.out_dir);
  std::filesystem::create_directories(out);
  llmbt::parser::safetensors::Tensors tensors;
  for (const auto& [name, t] : model.tensors()) {
    auto c = t.detach().contiguous().to(torch::kFloat);
    llmbt::parser::safetensors::Tensor e;
    e.shape = c.sizes().vec();
    e.data.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    tensors.emplace(name, std::move(e));
  }
  llmbt::parser::safetensors::write_file((out / "model.safetensors").string(), tensors);
  write_text(out / "config.json", config.to_json());
  vocab.write_file((out / "vocab.txt").string());

  // Probe lines: torch's logits, which the Eigen runtime must reproduce.
  const llmbt::parser::TokenClassifier runtime = llmbt::parser::TokenClassifier::load(o.out_dir);
  nlohmann::ordered_json probes = nlohmann::ordered_json::array();
  double worst = 0;
  for (std::size_t i = 0; i < std::min<std::size_t>(8, dev_lines.size()); ++i) {
    const Line& line = dev_lines[i * dev_lines.size() / 8];
    torch::NoGradGuard no_grad;
    auto [ids, mask] = pad({&line}, nullptr);
    auto logits = model.forward(ids, mask).contiguous();
    std::vector<float> expected(logits.data_ptr<float>(),
                                logits.data_ptr<float>() + logits.numel());
    const std::vector<float> got = runtime.logits(line.ids);
    for (std::size_t k = 0; k < got.size(); ++k)
      worst = std::max(worst, double(std::abs(got[k] - expected[k])));
    probes.push_back({{"ids", line.ids}, {"logits", expected}});
  }
  write_text(out / "reference.json", probes.dump() + "\n");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::ordered_json record = {
      {"seed", o.seed},
      {"corpus", {{"train", o.train}, {"dev", o.dev}, {"test", o.test}}},
      {"epochs", o.epochs},
      {"batch", o.batch},
      {"lr", o.lr},
      {"unk_rate", o.unk_rate},
      {"dropout", o.dropout},
      {"threads", o.threads},
      {"parameters",
       [&] {
         long n = 0;
         for (const auto& [name, t] : tensors) n += static_cast<long>(t.data.size());
         return n;
       }()},
      {"log", log},
      {"max_abs_logit_difference_eigen_vs_torch", worst},
      {"seconds", seconds}};
  write_text(out / "training.json", record.dump(2) + "\n");
  std::printf("wrote %s (%.0f s); Eigen runtime vs torch: max |logit difference| %.2e\n",
              o.out_dir.c_str(), seconds, worst);
  if (worst > 1e-3) {
    std::fprintf(stderr, "llmbt-train-parser: the Eigen forward pass differs from torch by %.2e\n",
                 worst);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"Train llmbt's keyword tagger (a small BERT) on the generated corpus"};
  app.add_option("--data", o.data_dir, "the data directory (corpus.yaml, scenes)")
      ->capture_default_str();
  app.add_option("--out", o.out_dir, "where to write the model")->capture_default_str();
  app.add_option("--seed", o.seed, "seed of the corpus, the weights and the batches")
      ->capture_default_str();
  app.add_option("--train", o.train, "answers to train on")->capture_default_str();
  app.add_option("--dev", o.dev, "answers to report F1 on")->capture_default_str();
  app.add_option("--epochs", o.epochs)->capture_default_str()->check(CLI::Range(1, 1000));
  app.add_option("--batch", o.batch)->capture_default_str()->check(CLI::Range(1, 4096));
  app.add_option("--lr", o.lr, "peak learning rate")->capture_default_str();
  app.add_option("--unk-rate", o.unk_rate, "share of training pieces replaced by [UNK]")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.5));
  app.add_option("--threads", o.threads)->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--hidden", o.model.hidden_size)
      ->capture_default_str()
      ->check(CLI::Range(8, 4096));
  app.add_option("--layers", o.model.num_layers)->capture_default_str()->check(CLI::Range(1, 48));
  app.add_option("--heads", o.model.num_heads)->capture_default_str()->check(CLI::Range(1, 64));
  app.add_option("--ffn", o.model.intermediate_size)
      ->capture_default_str()
      ->check(CLI::Range(8, 16384));
  app.add_option("--max-positions", o.model.max_positions)
      ->capture_default_str()
      ->check(CLI::Range(8, 4096));
  app.add_option("--vocab-size", o.vocab_size)
      ->capture_default_str()
      ->check(CLI::Range(100, 100000));
  try {
    app.parse(argc, argv);
    if (o.model.hidden_size % o.model.num_heads != 0)
      throw CLI::ValidationError("--hidden", "must be a multiple of --heads");
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "llmbt-train-parser: %s (see --help)\n", e.what());
    return 2;
  }
  try {
    return train(o);
  } catch (const llmbt::InputError& e) {
    std::fprintf(stderr, "llmbt-train-parser: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "llmbt-train-parser: %s\n", e.what());
    return 1;
  }
}
