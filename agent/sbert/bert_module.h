// Internal: the libtorch BERT network behind SentenceEncoder, shared by
// bert.cc and train.cc only (the only files that include torch).
#pragma once

#include <torch/torch.h>

#include <string>
#include <utility>
#include <vector>

#include "agent/sbert/bert.h"
#include "agent/sbert/tokenizer.h"

namespace zsn::agent::sbert {

struct BertLayerImpl : torch::nn::Module {
  BertLayerImpl(const BertConfig& c);
  torch::Tensor forward(const torch::Tensor& x, const torch::Tensor& mask_add);
  int heads;
  torch::nn::Linear query{nullptr}, key{nullptr}, value{nullptr}, attention_out{nullptr};
  torch::nn::LayerNorm attention_norm{nullptr};
  torch::nn::Linear intermediate{nullptr}, output{nullptr};
  torch::nn::LayerNorm output_norm{nullptr};
  torch::nn::Dropout attention_dropout{nullptr}, hidden_dropout{nullptr};
};
TORCH_MODULE(BertLayer);

struct BertModule : torch::nn::Module {
  explicit BertModule(const BertConfig& c);
  // ids, mask: [B, T] int64 (mask 1 for real tokens); returns token states [B, T, H].
  torch::Tensor forward(const torch::Tensor& ids, const torch::Tensor& mask);
  // Mean-pooled, L2-normalised sentence embeddings [B, H].
  torch::Tensor Embed(const torch::Tensor& ids, const torch::Tensor& mask);
  // (Hugging Face name, parameter) for every weight, in a fixed order.
  std::vector<std::pair<std::string, torch::Tensor>> NamedWeights();

  torch::nn::Embedding word{nullptr}, position{nullptr}, token_type{nullptr};
  torch::nn::LayerNorm embedding_norm{nullptr};
  torch::nn::Dropout embedding_dropout{nullptr};
  std::vector<BertLayer> layers;
};

// Token ids and mask of a batch, padded to its longest text.
std::pair<torch::Tensor, torch::Tensor> Batch(const Tokenizer& tokenizer, const std::vector<std::string>& texts,
                                              int max_length);

}  // namespace zsn::agent::sbert
