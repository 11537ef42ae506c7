#include "agent/sbert/bert.h"

#include <gtest/gtest.h>

#include "tests/agent/sbert/one_thread.h"

#include <cmath>
#include <filesystem>
#include <random>

#include "agent/sbert/safetensors.h"
#include "scenes/layout/file_io.h"
#include "core/error.h"

namespace zsn::agent::sbert {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kVocab = {"[PAD]", "[UNK]", "[CLS]", "[SEP]", "[MASK]", "bed", "##room", "chair",
                                         "table", "sink", "toilet", "sofa", "tv", ",", "a", "with"};

BertConfig Tiny() {
  BertConfig c;
  c.vocab_size = static_cast<int>(kVocab.size());
  c.hidden_size = 8;
  c.num_hidden_layers = 2;
  c.num_attention_heads = 2;
  c.intermediate_size = 12;
  c.max_position_embeddings = 16;
  return c;
}

// Every BertModel tensor of the tiny config with seeded random values.
TensorMap RandomWeights(const BertConfig& c, uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, 0.3f);
  TensorMap t;
  auto add = [&](const std::string& name, std::vector<int64_t> shape, float mean = 0.0f) {
    HostTensor h;
    h.shape = shape;
    h.data.resize(h.numel());
    for (float& v : h.data) v = mean + n(rng);
    t[name] = h;
  };
  const int64_t h = c.hidden_size, i = c.intermediate_size;
  add("embeddings.word_embeddings.weight", {c.vocab_size, h});
  add("embeddings.position_embeddings.weight", {c.max_position_embeddings, h});
  add("embeddings.token_type_embeddings.weight", {c.type_vocab_size, h});
  add("embeddings.LayerNorm.weight", {h}, 1.0f);
  add("embeddings.LayerNorm.bias", {h});
  for (int l = 0; l < c.num_hidden_layers; ++l) {
    const std::string p = "encoder.layer." + std::to_string(l) + ".";
    for (const char* m : {"attention.self.query", "attention.self.key", "attention.self.value", "attention.output.dense"}) {
      add(p + m + ".weight", {h, h});
      add(p + m + ".bias", {h});
    }
    add(p + "attention.output.LayerNorm.weight", {h}, 1.0f);
    add(p + "attention.output.LayerNorm.bias", {h});
    add(p + "intermediate.dense.weight", {i, h});
    add(p + "intermediate.dense.bias", {i});
    add(p + "output.dense.weight", {h, i});
    add(p + "output.dense.bias", {h});
    add(p + "output.LayerNorm.weight", {h}, 1.0f);
    add(p + "output.LayerNorm.bias", {h});
  }
  t["pooler.dense.weight"] = {{h, h}, std::vector<float>(h * h, 9.0f)};  // ignored by the encoder
  return t;
}

void WriteCheckpoint(const std::string& dir, const BertConfig& c, const TensorMap& t) {
  fs::create_directories(dir);
  scenes::WriteFileAtomic((fs::path(dir) / "config.json").string(), c.ToJson());
  std::string vocab;
  for (const auto& v : kVocab) vocab += v + "\n";
  scenes::WriteFileAtomic((fs::path(dir) / "vocab.txt").string(), vocab);
  WriteSafetensors((fs::path(dir) / "model.safetensors").string(), t);
}

// The network written out with loops, straight from the BERT paper and
// Hugging Face's BertModel: the reference the libtorch encoder must match.
using Mat = std::vector<std::vector<double>>;

Mat Linear(const Mat& x, const HostTensor& w, const HostTensor& b) {
  const int64_t out = w.shape[0], in = w.shape[1];
  Mat y(x.size(), std::vector<double>(out));
  for (size_t r = 0; r < x.size(); ++r) {
    for (int64_t o = 0; o < out; ++o) {
      double s = b.data[o];
      for (int64_t k = 0; k < in; ++k) s += w.data[o * in + k] * x[r][k];
      y[r][o] = s;
    }
  }
  return y;
}

Mat LayerNorm(const Mat& x, const HostTensor& g, const HostTensor& b, double eps) {
  Mat y = x;
  for (auto& row : y) {
    double mean = 0, var = 0;
    for (double v : row) mean += v;
    mean /= row.size();
    for (double v : row) var += (v - mean) * (v - mean);
    var /= row.size();
    for (size_t k = 0; k < row.size(); ++k) row[k] = (row[k] - mean) / std::sqrt(var + eps) * g.data[k] + b.data[k];
  }
  return y;
}

std::vector<double> Reference(const BertConfig& c, const TensorMap& t, const std::vector<int64_t>& ids) {
  const int h = c.hidden_size, heads = c.num_attention_heads, d = h / heads;
  const size_t n = ids.size();
  Mat x(n, std::vector<double>(h));
  for (size_t p = 0; p < n; ++p) {
    for (int k = 0; k < h; ++k) {
      x[p][k] = t.at("embeddings.word_embeddings.weight").data[ids[p] * h + k] +
                t.at("embeddings.position_embeddings.weight").data[p * h + k] +
                t.at("embeddings.token_type_embeddings.weight").data[k];
    }
  }
  x = LayerNorm(x, t.at("embeddings.LayerNorm.weight"), t.at("embeddings.LayerNorm.bias"), c.layer_norm_eps);
  for (int l = 0; l < c.num_hidden_layers; ++l) {
    const std::string p = "encoder.layer." + std::to_string(l) + ".";
    auto W = [&](const std::string& m) { return t.at(p + m + ".weight"); };
    auto B = [&](const std::string& m) { return t.at(p + m + ".bias"); };
    const Mat q = Linear(x, W("attention.self.query"), B("attention.self.query"));
    const Mat k = Linear(x, W("attention.self.key"), B("attention.self.key"));
    const Mat v = Linear(x, W("attention.self.value"), B("attention.self.value"));
    Mat ctx(n, std::vector<double>(h, 0.0));
    for (int hd = 0; hd < heads; ++hd) {
      for (size_t i = 0; i < n; ++i) {
        std::vector<double> s(n);
        double top = -1e300;
        for (size_t j = 0; j < n; ++j) {
          double dot = 0;
          for (int e = 0; e < d; ++e) dot += q[i][hd * d + e] * k[j][hd * d + e];
          s[j] = dot / std::sqrt(static_cast<double>(d));
          top = std::max(top, s[j]);
        }
        double z = 0;
        for (double& sj : s) z += (sj = std::exp(sj - top));
        for (size_t j = 0; j < n; ++j) {
          for (int e = 0; e < d; ++e) ctx[i][hd * d + e] += s[j] / z * v[j][hd * d + e];
        }
      }
    }
    Mat a = Linear(ctx, W("attention.output.dense"), B("attention.output.dense"));
    for (size_t i = 0; i < n; ++i) {
      for (int e = 0; e < h; ++e) a[i][e] += x[i][e];
    }
    a = LayerNorm(a, W("attention.output.LayerNorm"), B("attention.output.LayerNorm"), c.layer_norm_eps);
    Mat f = Linear(a, W("intermediate.dense"), B("intermediate.dense"));
    for (auto& row : f) {
      for (double& u : row) u = 0.5 * u * (1.0 + std::erf(u / std::sqrt(2.0)));  // GELU
    }
    Mat o = Linear(f, W("output.dense"), B("output.dense"));
    for (size_t i = 0; i < n; ++i) {
      for (int e = 0; e < h; ++e) o[i][e] += a[i][e];
    }
    x = LayerNorm(o, W("output.LayerNorm"), B("output.LayerNorm"), c.layer_norm_eps);
  }
  std::vector<double> mean(h, 0.0);
  for (const auto& row : x) {
    for (int e = 0; e < h; ++e) mean[e] += row[e] / n;
  }
  double norm = 0;
  for (double m : mean) norm += m * m;
  for (double& m : mean) m /= std::sqrt(norm);
  return mean;
}

class BertTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("zsn_bert_" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(BertTest, LoadedCheckpointMatchesTheReferenceComputation) {
  const BertConfig c = Tiny();
  const TensorMap t = RandomWeights(c, 7);
  WriteCheckpoint(dir_ + "/m", c, t);
  const auto enc = SentenceEncoder::Load(dir_ + "/m");
  for (const std::string text : {"a bedroom with a bed, a chair", "sink toilet", "tv", ""}) {
    const std::vector<float> got = enc->Embed(text);
    const std::vector<double> want = Reference(c, t, enc->tokenizer().Encode(text, c.max_position_embeddings).ids);
    ASSERT_EQ(got.size(), want.size());
    for (size_t k = 0; k < got.size(); ++k) EXPECT_NEAR(got[k], want[k], 2e-5) << "'" << text << "' dim " << k;
  }
  // A padded batch gives each text what it gets alone.
  const auto batch = enc->EmbedBatch({"tv", "a bedroom with a bed, a chair", "sofa"});
  const auto alone = enc->Embed("tv");
  for (size_t k = 0; k < alone.size(); ++k) EXPECT_NEAR(batch[0][k], alone[k], 1e-5);
  EXPECT_NEAR(Dot(batch[1], batch[1]), 1.0f, 1e-5);
}

TEST_F(BertTest, SaveThenLoadGivesTheSameEmbeddings) {
  const auto made = SentenceEncoder::Create(Tiny(), Tokenizer(kVocab), 3);
  made->Save(dir_ + "/saved");
  const auto back = SentenceEncoder::Load(dir_ + "/saved");
  EXPECT_EQ(made->Embed("a sofa with a tv"), back->Embed("a sofa with a tv"));
  // A "bert." prefix (BertForX checkpoints) is accepted.
  TensorMap t = ReadSafetensors(dir_ + "/saved/model.safetensors");
  TensorMap prefixed;
  for (auto& [name, tensor] : t) prefixed["bert." + name] = tensor;
  WriteSafetensors(dir_ + "/saved/model.safetensors", prefixed);
  EXPECT_EQ(SentenceEncoder::Load(dir_ + "/saved")->Embed("a sofa with a tv"), made->Embed("a sofa with a tv"));
}

TEST_F(BertTest, BadCheckpointsAreClearErrors) {
  const BertConfig c = Tiny();
  auto error = [&](TensorMap t, BertConfig cfg) {
    fs::remove_all(dir_ + "/bad");
    WriteCheckpoint(dir_ + "/bad", cfg, t);
    try {
      SentenceEncoder::Load(dir_ + "/bad");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  TensorMap missing = RandomWeights(c, 1);
  missing.erase("encoder.layer.1.output.dense.bias");
  EXPECT_NE(error(missing, c).find("'encoder.layer.1.output.dense.bias' is missing"), std::string::npos);
  TensorMap wrong = RandomWeights(c, 1);
  wrong["encoder.layer.0.intermediate.dense.weight"].shape = {6, 16};  // same count, wrong shape
  EXPECT_NE(error(wrong, c).find("has shape [6, 16], the config needs [12, 8]"), std::string::npos);
  BertConfig odd = c;
  odd.num_attention_heads = 3;
  EXPECT_NE(error(RandomWeights(c, 1), odd).find("does not divide"), std::string::npos);
  BertConfig more = c;
  more.vocab_size = 99;
  EXPECT_NE(error(RandomWeights(c, 1), more).find("vocab.txt has 16 tokens"), std::string::npos);
  EXPECT_THROW(SentenceEncoder::Load(dir_ + "/nowhere"), IoError);
}

}  // namespace
}  // namespace zsn::agent::sbert
