// Speed of the sentence encoder (issue: SBERT, section 6), one thread unless
// the name says otherwise:
//   BM_EmbedOne                  one scene description (about 12 tokens)
//   BM_EmbedOne32                one description of 30 tokens (the 32-token case)
//   BM_EmbedBatch/N              N descriptions in one call (items/s = descriptions/s)
//   BM_EmbedMiniLM               one description with the real all-MiniLM-L6-v2,
//                                when $ZSN_MINILM names its checkpoint directory
// The model: $ZSN_SBERT_MODEL, else the shipped agent/sbert/models/rooms.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "agent/sbert/bert.h"

namespace {

using namespace zsn::agent::sbert;

const SentenceEncoder& Model() {
  static const std::unique_ptr<SentenceEncoder> m = [] {
    SetTorchThreads(1);
    const char* env = std::getenv("ZSN_SBERT_MODEL");
    return SentenceEncoder::Load(env && *env ? env : "agent/sbert/models/rooms");
  }();
  return *m;
}

const std::string kShort = "bed, chest of drawers, lamp, nightstand, picture, window";
const std::string kLong =
    "bathtub, cabinet, counter, door, mirror, shower, sink, toilet, towel, window, plant, picture, shelving, "
    "lighting, stool";

void BM_EmbedOne(benchmark::State& state) {
  const SentenceEncoder& m = Model();
  for (auto _ : state) benchmark::DoNotOptimize(m.Embed(kShort));
  state.counters["tokens"] = static_cast<double>(m.tokenizer().Encode(kShort, m.max_length()).ids.size());
}
BENCHMARK(BM_EmbedOne)->Unit(benchmark::kMillisecond);

void BM_EmbedOne32(benchmark::State& state) {
  const SentenceEncoder& m = Model();
  for (auto _ : state) benchmark::DoNotOptimize(m.Embed(kLong));
  state.counters["tokens"] = static_cast<double>(m.tokenizer().Encode(kLong, m.max_length()).ids.size());
}
BENCHMARK(BM_EmbedOne32)->Unit(benchmark::kMillisecond);

void BM_EmbedBatch(benchmark::State& state) {
  const SentenceEncoder& m = Model();
  const std::vector<std::string> texts(static_cast<size_t>(state.range(0)), kShort);
  for (auto _ : state) benchmark::DoNotOptimize(m.EmbedBatch(texts));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_EmbedBatch)->Arg(8)->Arg(32)->Arg(128)->Unit(benchmark::kMillisecond);

void BM_EmbedMiniLM(benchmark::State& state) {
  const char* dir = std::getenv("ZSN_MINILM");
  if (!dir || !*dir) {
    state.SkipWithError("set ZSN_MINILM to an all-MiniLM-L6-v2 checkpoint directory");
    return;
  }
  static const std::unique_ptr<SentenceEncoder> m = SentenceEncoder::Load(dir);
  for (auto _ : state) benchmark::DoNotOptimize(m->Embed(kShort));
}
BENCHMARK(BM_EmbedMiniLM)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
