#include "agent/sbert/bert.h"

#include "core/shipped.h"

#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>
#include <ATen/Version.h>
#include <torch/version.h>

#include "agent/sbert/bert_module.h"
#include "agent/sbert/safetensors.h"
#include "core/file_io.h"
#include "core/error.h"

namespace zsn::agent::sbert {
namespace {

namespace fs = std::filesystem;

torch::nn::LayerNorm Norm(const BertConfig& c) {
  return torch::nn::LayerNorm(torch::nn::LayerNormOptions({c.hidden_size}).eps(c.layer_norm_eps));
}

}  // namespace

BertConfig BertConfig::FromJsonFile(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(api::ReadFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(path + ": not JSON: " + e.what());
  }
  BertConfig c;
  auto get_int = [&](const char* key, int& into, bool required) {
    if (!j.contains(key)) {
      if (required) throw FormatError(path + ": " + key + " is missing");
      return;
    }
    if (!j[key].is_number_integer() || j[key].get<int64_t>() <= 0) {
      throw FormatError(path + ": " + key + " must be a positive integer");
    }
    into = j[key].get<int>();
  };
  get_int("vocab_size", c.vocab_size, true);
  get_int("hidden_size", c.hidden_size, true);
  get_int("num_hidden_layers", c.num_hidden_layers, true);
  get_int("num_attention_heads", c.num_attention_heads, true);
  get_int("intermediate_size", c.intermediate_size, true);
  get_int("max_position_embeddings", c.max_position_embeddings, true);
  get_int("type_vocab_size", c.type_vocab_size, false);
  if (j.contains("layer_norm_eps")) c.layer_norm_eps = j["layer_norm_eps"].get<double>();
  if (j.contains("hidden_dropout_prob")) c.hidden_dropout_prob = j["hidden_dropout_prob"].get<double>();
  if (j.contains("attention_probs_dropout_prob")) {
    c.attention_probs_dropout_prob = j["attention_probs_dropout_prob"].get<double>();
  }
  const std::string act = j.value("hidden_act", "gelu");
  if (act != "gelu") throw FormatError(path + ": hidden_act '" + act + "' is not supported (gelu)");
  if (c.hidden_size % c.num_attention_heads != 0) {
    throw FormatError(path + ": num_attention_heads " + std::to_string(c.num_attention_heads) +
                      " does not divide hidden_size " + std::to_string(c.hidden_size));
  }
  return c;
}

std::string BertConfig::ToJson() const {
  return nlohmann::json{{"architectures", {"BertModel"}},
                        {"model_type", "bert"},
                        {"vocab_size", vocab_size},
                        {"hidden_size", hidden_size},
                        {"num_hidden_layers", num_hidden_layers},
                        {"num_attention_heads", num_attention_heads},
                        {"intermediate_size", intermediate_size},
                        {"max_position_embeddings", max_position_embeddings},
                        {"type_vocab_size", type_vocab_size},
                        {"layer_norm_eps", layer_norm_eps},
                        {"hidden_act", "gelu"},
                        {"hidden_dropout_prob", hidden_dropout_prob},
                        {"attention_probs_dropout_prob", attention_probs_dropout_prob}}
             .dump(2) +
         "\n";
}

BertLayerImpl::BertLayerImpl(const BertConfig& c) : heads(c.num_attention_heads) {
  query = register_module("query", torch::nn::Linear(c.hidden_size, c.hidden_size));
  key = register_module("key", torch::nn::Linear(c.hidden_size, c.hidden_size));
  value = register_module("value", torch::nn::Linear(c.hidden_size, c.hidden_size));
  attention_out = register_module("attention_out", torch::nn::Linear(c.hidden_size, c.hidden_size));
  attention_norm = register_module("attention_norm", Norm(c));
  intermediate = register_module("intermediate", torch::nn::Linear(c.hidden_size, c.intermediate_size));
  output = register_module("output", torch::nn::Linear(c.intermediate_size, c.hidden_size));
  output_norm = register_module("output_norm", Norm(c));
  attention_dropout = register_module("attention_dropout", torch::nn::Dropout(c.attention_probs_dropout_prob));
  hidden_dropout = register_module("hidden_dropout", torch::nn::Dropout(c.hidden_dropout_prob));
}

torch::Tensor BertLayerImpl::forward(const torch::Tensor& x, const torch::Tensor& mask_add) {
  const int64_t b = x.size(0), t = x.size(1), h = x.size(2), d = h / heads;
  auto split = [&](const torch::Tensor& y) { return y.view({b, t, heads, d}).transpose(1, 2); };
  const torch::Tensor q = split(query(x)), k = split(key(x)), v = split(value(x));
  torch::Tensor scores = torch::matmul(q, k.transpose(-2, -1)) / std::sqrt(static_cast<double>(d)) + mask_add;
  const torch::Tensor probs = attention_dropout(torch::softmax(scores, -1));
  const torch::Tensor context = torch::matmul(probs, v).transpose(1, 2).reshape({b, t, h});
  const torch::Tensor a = attention_norm(hidden_dropout(attention_out(context)) + x);
  return output_norm(hidden_dropout(output(torch::gelu(intermediate(a)))) + a);
}

BertModule::BertModule(const BertConfig& c) {
  word = register_module("word", torch::nn::Embedding(c.vocab_size, c.hidden_size));
  position = register_module("position", torch::nn::Embedding(c.max_position_embeddings, c.hidden_size));
  token_type = register_module("token_type", torch::nn::Embedding(c.type_vocab_size, c.hidden_size));
  embedding_norm = register_module("embedding_norm", Norm(c));
  embedding_dropout = register_module("embedding_dropout", torch::nn::Dropout(c.hidden_dropout_prob));
  for (int i = 0; i < c.num_hidden_layers; ++i) {
    layers.push_back(register_module("layer" + std::to_string(i), BertLayer(c)));
  }
}

torch::Tensor BertModule::forward(const torch::Tensor& ids, const torch::Tensor& mask) {
  const int64_t t = ids.size(1);
  const torch::Tensor positions = torch::arange(t, torch::kLong).unsqueeze(0);
  torch::Tensor x = word(ids) + position(positions) + token_type(torch::zeros_like(ids));
  x = embedding_dropout(embedding_norm(x));
  // Padding gets a large negative score before the softmax.
  const torch::Tensor mask_add = (1.0 - mask.to(torch::kFloat)).unsqueeze(1).unsqueeze(2) * -1e9;
  for (auto& layer : layers) x = layer->forward(x, mask_add);
  return x;
}

torch::Tensor BertModule::Embed(const torch::Tensor& ids, const torch::Tensor& mask) {
  const torch::Tensor states = forward(ids, mask);
  const torch::Tensor m = mask.to(torch::kFloat).unsqueeze(-1);
  const torch::Tensor mean = (states * m).sum(1) / m.sum(1).clamp_min(1e-9);
  return torch::nn::functional::normalize(mean, torch::nn::functional::NormalizeFuncOptions().p(2).dim(1).eps(1e-12));
}

std::vector<std::pair<std::string, torch::Tensor>> BertModule::NamedWeights() {
  std::vector<std::pair<std::string, torch::Tensor>> w = {
      {"embeddings.word_embeddings.weight", word->weight},
      {"embeddings.position_embeddings.weight", position->weight},
      {"embeddings.token_type_embeddings.weight", token_type->weight},
      {"embeddings.LayerNorm.weight", embedding_norm->weight},
      {"embeddings.LayerNorm.bias", embedding_norm->bias},
  };
  for (size_t i = 0; i < layers.size(); ++i) {
    const std::string p = "encoder.layer." + std::to_string(i) + ".";
    BertLayerImpl& l = *layers[i];
    auto lin = [&](const std::string& name, torch::nn::Linear& m) {
      w.push_back({p + name + ".weight", m->weight});
      w.push_back({p + name + ".bias", m->bias});
    };
    auto norm = [&](const std::string& name, torch::nn::LayerNorm& m) {
      w.push_back({p + name + ".weight", m->weight});
      w.push_back({p + name + ".bias", m->bias});
    };
    lin("attention.self.query", l.query);
    lin("attention.self.key", l.key);
    lin("attention.self.value", l.value);
    lin("attention.output.dense", l.attention_out);
    norm("attention.output.LayerNorm", l.attention_norm);
    lin("intermediate.dense", l.intermediate);
    lin("output.dense", l.output);
    norm("output.LayerNorm", l.output_norm);
  }
  return w;
}

std::pair<torch::Tensor, torch::Tensor> Batch(const Tokenizer& tokenizer, const std::vector<std::string>& texts,
                                              int max_length) {
  std::vector<Encoding> enc;
  size_t longest = 2;
  for (const std::string& t : texts) {
    enc.push_back(tokenizer.Encode(t, max_length));
    longest = std::max(longest, enc.back().ids.size());
  }
  torch::Tensor ids = torch::full({static_cast<int64_t>(texts.size()), static_cast<int64_t>(longest)},
                                  tokenizer.pad_id(), torch::kLong);
  torch::Tensor mask = torch::zeros_like(ids);
  auto ia = ids.accessor<int64_t, 2>();
  auto ma = mask.accessor<int64_t, 2>();
  for (size_t i = 0; i < enc.size(); ++i) {
    for (size_t k = 0; k < enc[i].ids.size(); ++k) {
      ia[i][k] = enc[i].ids[k];
      ma[i][k] = 1;
    }
  }
  return {ids, mask};
}

SentenceEncoder::SentenceEncoder(BertConfig config, Tokenizer tokenizer)
    : config_(std::move(config)), tokenizer_(std::move(tokenizer)), module_(std::make_shared<BertModule>(config_)) {
  module_->eval();
}

SentenceEncoder::~SentenceEncoder() = default;

std::unique_ptr<SentenceEncoder> SentenceEncoder::Create(const BertConfig& config, Tokenizer tokenizer, uint64_t seed) {
  BertConfig c = config;
  c.vocab_size = static_cast<int>(tokenizer.vocab().size());
  torch::manual_seed(seed);
  std::unique_ptr<SentenceEncoder> e(new SentenceEncoder(c, std::move(tokenizer)));
  torch::NoGradGuard no_grad;
  for (auto& [name, t] : e->module_->NamedWeights()) {
    if (name.find("LayerNorm.weight") != std::string::npos) {
      t.fill_(1.0);
    } else if (name.find(".bias") != std::string::npos) {
      t.zero_();
    } else {
      t.normal_(0.0, 0.02);
    }
  }
  return e;
}

std::unique_ptr<SentenceEncoder> SentenceEncoder::Load(const std::string& asked) {
  const std::string dir = api::ShippedPath(asked);
  const fs::path d(dir);
  if (!fs::is_directory(d)) throw IoError(dir + ": not a model directory (config.json, vocab.txt, model.safetensors)");
  BertConfig config = BertConfig::FromJsonFile((d / "config.json").string());
  Tokenizer tokenizer = Tokenizer::FromVocabFile((d / "vocab.txt").string());
  if (static_cast<int>(tokenizer.vocab().size()) != config.vocab_size) {
    throw FormatError(dir + ": vocab.txt has " + std::to_string(tokenizer.vocab().size()) + " tokens, config.json says " +
                      std::to_string(config.vocab_size));
  }
  const std::string weights = (d / "model.safetensors").string();
  const TensorMap tensors = ReadSafetensors(weights);
  std::unique_ptr<SentenceEncoder> e(new SentenceEncoder(config, std::move(tokenizer)));
  torch::NoGradGuard no_grad;
  for (auto& [name, param] : e->module_->NamedWeights()) {
    auto it = tensors.find(name);
    if (it == tensors.end()) it = tensors.find("bert." + name);
    if (it == tensors.end()) throw FormatError(weights + ": tensor '" + name + "' is missing");
    const HostTensor& h = it->second;
    const std::vector<int64_t> want(param.sizes().begin(), param.sizes().end());
    if (h.shape != want) {
      auto text = [](const std::vector<int64_t>& s) {
        std::string out = "[";
        for (size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
        return out + "]";
      };
      throw FormatError(weights + ": tensor '" + it->first + "' has shape " + text(h.shape) + ", the config needs " +
                        text(want));
    }
    param.copy_(torch::from_blob(const_cast<float*>(h.data.data()), param.sizes(), torch::kFloat));
  }
  return e;
}

std::unique_ptr<SentenceEncoder> SentenceEncoder::Clone() const {
  std::unique_ptr<SentenceEncoder> e(new SentenceEncoder(config_, tokenizer_));
  torch::NoGradGuard no_grad;
  auto mine = module_->NamedWeights();
  auto theirs = e->module_->NamedWeights();
  for (size_t i = 0; i < mine.size(); ++i) theirs[i].second.copy_(mine[i].second);
  return e;
}

void SentenceEncoder::Save(const std::string& dir) const {
  fs::create_directories(dir);
  TensorMap tensors;
  for (auto& [name, param] : module_->NamedWeights()) {
    const torch::Tensor c = param.detach().contiguous().to(torch::kFloat);
    HostTensor h;
    h.shape.assign(c.sizes().begin(), c.sizes().end());
    h.data.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    tensors.emplace(name, std::move(h));
  }
  WriteSafetensors((fs::path(dir) / "model.safetensors").string(), tensors, {{"format", "pt"}});
  api::WriteFileAtomic((fs::path(dir) / "config.json").string(), config_.ToJson());
  std::string vocab;
  for (const std::string& t : tokenizer_.vocab()) vocab += t + "\n";
  api::WriteFileAtomic((fs::path(dir) / "vocab.txt").string(), vocab);
}

std::vector<std::vector<float>> SentenceEncoder::EmbedBatch(const std::vector<std::string>& texts) const {
  std::vector<std::vector<float>> out;
  if (texts.empty()) return out;
  torch::InferenceMode guard;
  auto [ids, mask] = Batch(tokenizer_, texts, config_.max_position_embeddings);
  const torch::Tensor e = module_->Embed(ids, mask).contiguous();
  for (int64_t i = 0; i < e.size(0); ++i) {
    const float* p = e[i].data_ptr<float>();
    out.emplace_back(p, p + e.size(1));
  }
  return out;
}

std::vector<float> SentenceEncoder::Embed(const std::string& text) const { return EmbedBatch({text}).front(); }

void SetTorchThreads(int threads) { torch::set_num_threads(std::max(1, threads)); }

float Dot(const std::vector<float>& a, const std::vector<float>& b) {
  float s = 0.0f;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) s += a[i] * b[i];
  return s;
}

std::string TorchCpuCapability() {
  const std::string config = at::show_config();
  const std::string key = "CPU capability usage: ";
  const size_t at = config.find(key);
  if (at == std::string::npos) return "unknown";
  const size_t end = config.find('\n', at);
  return config.substr(at + key.size(), end == std::string::npos ? std::string::npos : end - at - key.size());
}

std::string TorchVersion() {
  return std::to_string(TORCH_VERSION_MAJOR) + "." + std::to_string(TORCH_VERSION_MINOR) + "." +
         std::to_string(TORCH_VERSION_PATCH);
}

}  // namespace zsn::agent::sbert
