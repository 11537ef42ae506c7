#include "agent/sbert/train.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "agent/sbert/bert_module.h"
#include "agent/sbert/classifier.h"
#include "core/error.h"
#include "core/rng.h"

namespace zsn::agent::sbert {
namespace {

constexpr double kScale = 20.0;  // sentence-transformers' MultipleNegativesRankingLoss default

// Linear warm-up over the first 10% of the steps, then linear decay to 0.
double LearningRate(double base, int step, int total) {
  const int warm = std::max(1, total / 10);
  if (step < warm) return base * (step + 1) / warm;
  return base * std::max(0.0, static_cast<double>(total - step) / std::max(1, total - warm));
}

void SetLr(torch::optim::AdamW& opt, double lr) {
  for (auto& group : opt.param_groups()) static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
}

struct StepResult {
  double loss = 0.0, accuracy = 0.0;
};

// One MultipleNegativesRankingLoss step: anchors against positives (and negatives).
StepResult Step(SentenceEncoder& enc, torch::optim::AdamW& opt, const std::vector<std::string>& anchors,
                const std::vector<std::string>& candidates, double clip) {
  BertModule& m = enc.module();
  m.train();
  auto [ai, am] = Batch(enc.tokenizer(), anchors, enc.max_length());
  auto [ci, cm] = Batch(enc.tokenizer(), candidates, enc.max_length());
  const torch::Tensor a = m.Embed(ai, am), c = m.Embed(ci, cm);
  const torch::Tensor scores = torch::matmul(a, c.t()) * kScale;
  const torch::Tensor labels = torch::arange(static_cast<int64_t>(anchors.size()), torch::kLong);
  const torch::Tensor loss = torch::nn::functional::cross_entropy(scores, labels);
  opt.zero_grad();
  loss.backward();
  torch::nn::utils::clip_grad_norm_(m.parameters(), clip);
  opt.step();
  m.eval();
  StepResult r;
  r.loss = loss.item<double>();
  r.accuracy = scores.argmax(1).eq(labels).to(torch::kFloat).mean().item<double>();
  return r;
}

template <typename T>
void Shuffle(std::vector<T>& v, Rng& rng) {
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<size_t>(rng.Int(0, static_cast<int>(i) - 1))]);
}

}  // namespace

std::unique_ptr<SentenceEncoder> Pretrain(const std::vector<TextPair>& pairs, const std::vector<std::string>& extra_texts,
                                          const PretrainOptions& o, const TrainLogger& log) {
  if (pairs.size() < static_cast<size_t>(o.batch)) throw Error("Pretrain: fewer pairs than one batch");
  std::vector<std::string> texts = extra_texts;
  for (const TextPair& p : pairs) {
    texts.push_back(p.anchor);
    texts.push_back(p.positive);
  }
  Tokenizer tokenizer(BuildWordPieceVocab(texts, o.vocab));
  log("vocabulary: " + std::to_string(tokenizer.vocab().size()) + " tokens from " + std::to_string(texts.size()) +
      " texts");
  auto enc = SentenceEncoder::Create(o.config, std::move(tokenizer), o.seed);
  torch::manual_seed(o.seed + 1);
  torch::optim::AdamW opt(enc->module().parameters(), torch::optim::AdamWOptions(o.lr).weight_decay(0.01));
  Rng rng(o.seed + 2);
  std::vector<size_t> order(pairs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  Shuffle(order, rng);
  size_t next = 0;
  double loss_sum = 0.0, acc_sum = 0.0;
  int window = 0;
  for (int step = 0; step < o.steps; ++step) {
    std::vector<std::string> a, p;
    std::set<std::string> seen;  // one pair per anchor in a batch: no duplicate "negatives"
    while (static_cast<int>(a.size()) < o.batch) {
      if (next == order.size()) {
        Shuffle(order, rng);
        next = 0;
      }
      const TextPair& tp = pairs[order[next++]];
      if (!seen.insert(tp.anchor).second || !seen.insert("\x01" + tp.positive).second) continue;
      a.push_back(tp.anchor);
      p.push_back(tp.positive);
    }
    SetLr(opt, LearningRate(o.lr, step, o.steps));
    const StepResult r = Step(*enc, opt, a, p, o.clip);
    loss_sum += r.loss;
    acc_sum += r.accuracy;
    ++window;
    if ((step + 1) % o.log_every == 0 || step + 1 == o.steps) {
      char line[160];
      std::snprintf(line, sizeof line, "pretrain step %d/%d loss %.4f in-batch accuracy %.3f lr %.2e", step + 1, o.steps,
          loss_sum / window, acc_sum / window, LearningRate(o.lr, step, o.steps));
      log(line);
      loss_sum = acc_sum = 0.0;
      window = 0;
    }
  }
  return enc;
}

std::vector<Triplet> MakeTriplets(const SentenceEncoder& base, const std::vector<RoomSample>& train,
                                  const FinetuneOptions& o, TripletStats* stats) {
  std::shared_ptr<const SentenceEncoder> shared(&base, [](const SentenceEncoder*) {});
  const EmbeddingClassifier judge(shared, 0.05, "base");
  const std::vector<api::RoomType> types = api::AllRoomTypes();
  auto index = [&](api::RoomType r) { return static_cast<size_t>(std::find(types.begin(), types.end(), r) - types.begin()); };
  std::map<std::string, size_t> alone;  // object -> the base model's top-1 room for it alone
  auto top1 = [&](const std::string& object) {
    auto it = alone.find(object);
    if (it != alone.end()) return it->second;
    const std::vector<double> p = judge.Classify({object});
    const size_t best = static_cast<size_t>(std::max_element(p.begin(), p.end()) - p.begin());
    alone.emplace(object, best);
    return best;
  };
  TripletStats st;
  struct Clean {
    std::vector<std::string> objects;
    size_t room;
    std::vector<int> assigned;  // per room: objects the base model puts there alone
  };
  std::vector<Clean> cleaned;
  for (const RoomSample& s : train) {
    ++st.rooms;
    const std::set<std::string> unique(s.objects.begin(), s.objects.end());
    std::vector<std::string> objs(unique.begin(), unique.end());
    objs.erase(std::remove(objs.begin(), objs.end(), std::string()), objs.end());
    if (objs.empty()) continue;
    const size_t room = index(s.room);
    // Greedy pass: drop the object whose removal most raises P(room), while one does.
    double p = judge.Classify(objs)[room];
    const size_t may_drop = static_cast<size_t>(o.greedy_max_drop * objs.size());
    size_t dropped = 0;
    while (objs.size() > 1 && dropped < may_drop) {
      std::vector<std::vector<std::string>> fewer;
      for (size_t i = 0; i < objs.size(); ++i) {
        fewer.push_back(objs);
        fewer.back().erase(fewer.back().begin() + static_cast<long>(i));
      }
      const std::vector<std::vector<double>> q = judge.ClassifyBatch(fewer);
      size_t best_i = objs.size();
      double best_p = p;
      for (size_t i = 0; i < q.size(); ++i) {
        if (q[i][room] > best_p) {
          best_p = q[i][room];
          best_i = i;
        }
      }
      if (best_i == objs.size()) break;
      objs.erase(objs.begin() + static_cast<long>(best_i));
      p = best_p;
      ++dropped;
      ++st.dropped_objects;
    }
    Clean c{objs, room, std::vector<int>(types.size(), 0)};
    for (const std::string& obj : objs) ++c.assigned[top1(obj)];
    cleaned.push_back(std::move(c));
  }
  Rng rng(o.seed + 11);
  std::vector<Triplet> out;
  for (const Clean& c : cleaned) {
    const double share = static_cast<double>(c.assigned[c.room]) / c.objects.size();
    if (share < o.positive_min) {
      ++st.not_positive;
      continue;
    }
    std::vector<size_t> negatives;
    for (size_t j = 0; j < cleaned.size(); ++j) {
      const Clean& n = cleaned[j];
      if (n.room != c.room && static_cast<double>(n.assigned[c.room]) / n.objects.size() <= o.negative_max) {
        negatives.push_back(j);
      }
    }
    if (negatives.empty()) continue;
    const Clean& neg = cleaned[negatives[static_cast<size_t>(rng.Int(0, static_cast<int>(negatives.size()) - 1))]];
    out.push_back({std::string(api::RoomTypeText(types[c.room])), Describe(c.objects), Describe(neg.objects), types[c.room]});
  }
  st.kept = static_cast<int>(out.size());
  if (stats) *stats = st;
  return out;
}

std::unique_ptr<SentenceEncoder> Finetune(const SentenceEncoder& base, const std::vector<Triplet>& triplets,
                                          const std::vector<RoomSample>& val, const FinetuneOptions& o,
                                          const TrainLogger& log) {
  if (triplets.empty()) throw Error("Finetune: no triplets");
  std::shared_ptr<SentenceEncoder> enc(base.Clone().release());
  torch::manual_seed(o.seed + 1);
  torch::optim::AdamW opt(enc->module().parameters(), torch::optim::AdamWOptions(o.lr).weight_decay(0.01));
  Rng rng(o.seed + 3);
  auto val_top1 = [&] { return Evaluate(EmbeddingClassifier(enc, 0.05), val).top1; };
  double best = val_top1();
  std::unique_ptr<SentenceEncoder> best_model = enc->Clone();
  {
    char line[120];
    std::snprintf(line, sizeof line, "finetune: %zu triplets, validation top-1 before %.4f", triplets.size(), best);
    log(line);
  }
  // Batches of distinct rooms (an anchor's in-batch negatives are other rooms' descriptions).
  const int batches_per_epoch = std::max<int>(1, static_cast<int>((triplets.size() + o.batch - 1) / o.batch));
  const int total = o.epochs * batches_per_epoch;
  int step = 0, since_best = 0;
  std::vector<size_t> order(triplets.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    Shuffle(order, rng);
    std::vector<size_t> pending(order.begin(), order.end());
    double loss_sum = 0.0;
    int batches = 0;
    while (!pending.empty()) {
      std::vector<std::string> a, cand_pos, cand_neg;
      std::set<int> rooms;
      std::vector<size_t> rest;
      for (size_t idx : pending) {
        const Triplet& t = triplets[idx];
        if (static_cast<int>(a.size()) < o.batch && rooms.insert(static_cast<int>(t.room)).second) {
          a.push_back(t.anchor);
          cand_pos.push_back(t.positive);
          cand_neg.push_back(t.negative);
        } else {
          rest.push_back(idx);
        }
      }
      pending.swap(rest);
      std::vector<std::string> candidates = cand_pos;
      candidates.insert(candidates.end(), cand_neg.begin(), cand_neg.end());
      SetLr(opt, LearningRate(o.lr, std::min(step, total - 1), total));
      loss_sum += Step(*enc, opt, a, candidates, o.clip).loss;
      ++batches;
      ++step;
    }
    const double top1 = val_top1();
    char line[160];
    std::snprintf(line, sizeof line, "finetune epoch %d/%d loss %.4f validation top-1 %.4f%s", epoch + 1, o.epochs,
        loss_sum / std::max(1, batches), top1, top1 > best ? " (best)" : "");
    log(line);
    if (top1 > best) {
      best = top1;
      best_model = enc->Clone();
      since_best = 0;
    } else if (++since_best >= o.patience) {
      log("early stop: no better validation top-1 in " + std::to_string(o.patience) + " epochs");
      break;
    }
  }
  return best_model;
}

}  // namespace zsn::agent::sbert
