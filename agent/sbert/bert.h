// A BERT sentence encoder as sentence-transformers runs one: WordPiece ids ->
// embeddings (word + position + token type, LayerNorm) -> N transformer layers
// (multi-head self-attention, GELU feed-forward, post-LayerNorm residuals) ->
// mean pooling over the real tokens -> L2 normalisation.
//
// A model is a Hugging Face checkpoint directory: config.json (BertConfig
// fields), vocab.txt and model.safetensors with BertModel's tensor names (a
// "bert." prefix is accepted; the pooler and heads are ignored). So a user
// with sentence-transformers/all-MiniLM-L6-v2 on disk loads the real model
// with --model DIR; models made here are saved the same way.
//
// libtorch stays inside this module's .cc files (bert_module.h is internal).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "agent/sbert/tokenizer.h"

namespace zsn::agent::sbert {

struct BertConfig {
  int vocab_size = 0;
  int hidden_size = 128;
  int num_hidden_layers = 2;
  int num_attention_heads = 2;
  int intermediate_size = 512;
  int max_position_embeddings = 64;
  int type_vocab_size = 2;
  double layer_norm_eps = 1e-12;
  double hidden_dropout_prob = 0.1;
  double attention_probs_dropout_prob = 0.1;

  // Errors name the file and the field (a missing size, an activation other
  // than gelu, heads that do not divide the hidden size).
  static BertConfig FromJsonFile(const std::string& path);
  std::string ToJson() const;
};

struct BertModule;  // the libtorch network (bert_module.h)

class SentenceEncoder {
 public:
  // A checkpoint directory; errors name the file and, for tensors, the name,
  // the expected and the found shape.
  static std::unique_ptr<SentenceEncoder> Load(const std::string& dir);
  // A new network with seeded random weights (BERT's: normal(0, 0.02), LayerNorm 1 and 0).
  static std::unique_ptr<SentenceEncoder> Create(const BertConfig& config, Tokenizer tokenizer, uint64_t seed);
  ~SentenceEncoder();

  // A copy with its own weights.
  std::unique_ptr<SentenceEncoder> Clone() const;
  // config.json, vocab.txt, model.safetensors (written atomically).
  void Save(const std::string& dir) const;

  // L2-normalised sentence embeddings (dim() floats each), in inference mode.
  std::vector<float> Embed(const std::string& text) const;
  std::vector<std::vector<float>> EmbedBatch(const std::vector<std::string>& texts) const;

  int dim() const { return config_.hidden_size; }
  int max_length() const { return config_.max_position_embeddings; }
  const BertConfig& config() const { return config_; }
  const Tokenizer& tokenizer() const { return tokenizer_; }
  BertModule& module() const { return *module_; }  // for training (train.cc)

 private:
  SentenceEncoder(BertConfig config, Tokenizer tokenizer);
  BertConfig config_;
  Tokenizer tokenizer_;
  std::shared_ptr<BertModule> module_;
};

// libtorch's intra-op threads (torch::set_num_threads) for every encoder in the process.
void SetTorchThreads(int threads);

// Cosine of two L2-normalised embeddings.
float Dot(const std::vector<float>& a, const std::vector<float>& b);

// The libtorch version compiled against (its header's), for run.json.
std::string TorchVersion();
// The CPU kernels libtorch dispatches to in this process ("NO AVX", "AVX2",
// "AVX512": its configuration's "CPU capability usage"; ATEN_CPU_CAPABILITY
// lowers it), for run.json; "unknown" if the configuration does not say.
std::string TorchCpuCapability();

}  // namespace zsn::agent::sbert
