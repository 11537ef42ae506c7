#include "agent/diffusion/training/train.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "agent/diffusion/observation.h"
#include "agent/diffusion/unet.h"
#include "core/error.h"
#include "core/rng.h"

namespace zsn::agent::diffusion {

PlanGrid ShiftWithinMargin(const PlanGrid& g, int dr, int dc) {
  const int n = g.size;
  int top = n, bottom = -1, left = n, right = -1;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      if (g.at(r, c) == kOutside) continue;
      top = std::min(top, r);
      bottom = std::max(bottom, r);
      left = std::min(left, c);
      right = std::max(right, c);
    }
  }
  if (bottom < 0) return g;
  dr = std::clamp(dr, -top, n - 1 - bottom);
  dc = std::clamp(dc, -left, n - 1 - right);
  PlanGrid out(n, kOutside, g.cell);
  out.name = g.name;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const int rr = r + dr, cc = c + dc;
      if (out.InBounds(rr, cc)) out.at(rr, cc) = g.at(r, c);
    }
  }
  return out;
}

namespace {

void SetLr(torch::optim::AdamW& opt, double lr) {
  for (auto& group : opt.param_groups()) static_cast<torch::optim::AdamWOptions&>(group.options()).lr(lr);
}

}  // namespace

namespace {

// Errors for training inputs that do not fit the model or each other.
void CheckTrainingInputs(const std::vector<PlanGrid>& plans, const std::vector<double>& weights,
                         const ModelConfig& config, const TrainOptions& o, const std::vector<ObservedPlan>& pairs) {
  if (plans.empty()) throw Error("train diffusion: no plans");
  if (!weights.empty() && weights.size() != plans.size()) throw Error("train diffusion: one weight per plan");
  for (const PlanGrid& g : plans) CheckGrid(g, config.size, /*allow_unknown=*/false, "train diffusion: plan " + g.name);
  if (o.steps < 1 || o.batch < 1) throw Error("train diffusion: steps and batch must be >= 1");
  if (o.pair_share < 0.0 || o.pair_share > 1.0) throw Error("train diffusion: the pairs' share must be in [0, 1]");
  if (o.pair_share > 0.0 && (pairs.empty() || !config.conditional)) {
    throw Error("train diffusion: a share of pairs needs pairs and a conditional model");
  }
  for (const ObservedPlan& p : pairs) {
    CheckGrid(p.plan, config.size, /*allow_unknown=*/false, "train diffusion: pair " + p.plan.name);
    CheckGrid(p.observed, config.size, /*allow_unknown=*/true, "train diffusion: pair " + p.plan.name);
  }
}

// The initial weights (a model to start from, when given) and the moving
// average's copy of them.
void StartWeights(const TrainOptions& o, const ModelConfig& config, std::vector<torch::Tensor>& params,
                  std::vector<torch::Tensor>& ema_params) {
  torch::NoGradGuard no_grad;
  if (!o.init.empty()) {
    const std::unique_ptr<DiffusionModel> init = DiffusionModel::Load(o.init);
    const ModelConfig& ic = init->config();
    std::vector<torch::Tensor> from = init->impl().net->parameters();
    bool same = ic.size == config.size && ic.classes == config.classes && ic.base_channels == config.base_channels &&
                ic.conditional == config.conditional && ic.mults == config.mults && ic.patch == config.patch &&
                ic.timesteps == config.timesteps && from.size() == params.size();
    for (size_t i = 0; same && i < params.size(); ++i) same = from[i].sizes() == params[i].sizes();
    if (!same) throw Error("train diffusion: the model to start from (" + o.init + ") has another shape");
    for (size_t i = 0; i < params.size(); ++i) params[i].copy_(from[i]);
  }
  for (size_t i = 0; i < params.size(); ++i) ema_params[i].copy_(params[i]);
}

// One step's batch: plans (a pair's, or a plan turned, mirrored and shifted),
// the agent's observation of each pair (else empty), the noise levels and
// the observed cells' mask.
struct TrainingBatch {
  std::vector<PlanGrid> batch, seen;  // seen: the agent's observation of a pair, else empty
  std::vector<int64_t> levels;
  torch::Tensor mask;
};

TrainingBatch SampleBatch(Rng& rng, const std::vector<PlanGrid>& plans, const std::vector<double>& w,
                          const std::vector<ObservedPlan>& pairs, const ModelConfig& config, const TrainOptions& o) {
  const int shift_max = config.size / 2;
  TrainingBatch out;
  std::vector<PlanGrid>& batch = out.batch;
  std::vector<PlanGrid>& seen = out.seen;
  batch.reserve(o.batch);
  seen.resize(o.batch);
  std::vector<int64_t>& levels = out.levels;
  out.mask = torch::zeros({o.batch, 1, config.size, config.size}, torch::kFloat);
  float* mp = out.mask.data_ptr<float>();
  for (int b = 0; b < o.batch; ++b) {
    if (o.pair_share > 0.0 && rng.Uniform() < o.pair_share) {
      const ObservedPlan& p = pairs[rng.Int(0, static_cast<int>(pairs.size()) - 1)];
      const int k = rng.Int(0, 7);
      batch.push_back(Dihedral(p.plan, k));
      seen[b] = Dihedral(p.observed, k);
      levels.push_back(rng.Int(0, config.timesteps - 1));
      for (size_t i = 0; i < seen[b].cells.size(); ++i) mp[b * seen[b].cells.size() + i] = seen[b].cells[i] != kUnknown;
      continue;
    }
    const PlanGrid& g = plans[rng.Pick(w)];
    PlanGrid a = Dihedral(g, rng.Int(0, 7));
    batch.push_back(ShiftWithinMargin(a, rng.Int(-shift_max, shift_max), rng.Int(-shift_max, shift_max)));
    levels.push_back(rng.Int(0, config.timesteps - 1));
    // The observation: what a robot sees exploring 10-70% of the house, or nothing.
    if (config.conditional && rng.Uniform() < o.observed_share) {
      const Observation obs = Explore(batch.back(), rng.Uniform(o.min_observed, o.max_observed), rng.Next());
      for (size_t i = 0; i < obs.mask.size(); ++i) mp[b * obs.mask.size() + i] = obs.mask[i];
    }
  }
  return out;
}

}  // namespace

TrainResult TrainDiffusion(const std::vector<PlanGrid>& plans, const std::vector<double>& weights,
                           const ModelConfig& config, const TrainOptions& o, const DiffusionLogger& log,
                           const std::vector<ObservedPlan>& pairs) {
  CheckTrainingInputs(plans, weights, config, o, pairs);
  const std::vector<double> w = weights.empty() ? std::vector<double>(plans.size(), 1.0) : weights;

  TrainResult result;
  result.model = DiffusionModel::Create(config, o.seed);
  UNet net = result.model->impl().net;
  // The moving average starts as a copy of the initial weights.
  std::unique_ptr<DiffusionModel> ema_model = DiffusionModel::Create(config, o.seed);
  UNet ema = ema_model->impl().net;
  std::vector<torch::Tensor> params = net->parameters(), ema_params = ema->parameters();
  StartWeights(o, config, params, ema_params);
  torch::manual_seed(o.seed + 1);
  at::Generator gen = at::detail::createCPUGenerator(o.seed + 2);
  Rng rng(o.seed + 3);
  torch::optim::AdamW opt(net->parameters(), torch::optim::AdamWOptions(o.lr).weight_decay(0.01));
  net->train();

  std::vector<double> ab(config.timesteps);
  for (int t = 0; t < config.timesteps; ++t) ab[t] = AlphaBar(t, config.timesteps);
  const auto start = std::chrono::steady_clock::now();
  const int warm = std::max(1, static_cast<int>(o.warmup * o.steps));
  double window = 0.0;
  int in_window = 0;
  for (int step = 1; step <= o.steps; ++step) {
    TrainingBatch tb = SampleBatch(rng, plans, w, pairs, config, o);
    std::vector<PlanGrid>& batch = tb.batch;
    std::vector<PlanGrid>& seen = tb.seen;
    const std::vector<int64_t>& levels = tb.levels;
    const torch::Tensor& mask = tb.mask;
    std::vector<const PlanGrid*> ptrs;
    for (const PlanGrid& g : batch) ptrs.push_back(&g);
    const torch::Tensor x0 = EncodePlans(ptrs, config.classes);
    const torch::Tensor target = x0.argmax(1);
    const torch::Tensor t = torch::tensor(levels, torch::kLong);
    std::vector<float> sa, sb;
    for (int64_t l : levels) {
      sa.push_back(static_cast<float>(std::sqrt(ab[l])));
      sb.push_back(static_cast<float>(std::sqrt(1 - ab[l])));
    }
    const torch::Tensor a = torch::tensor(sa).view({-1, 1, 1, 1}), s = torch::tensor(sb).view({-1, 1, 1, 1});
    const torch::Tensor xt = a * x0 + s * at::randn(x0.sizes(), gen, torch::kFloat);
    const double lr = step <= warm ? o.lr * step / warm
                                   : o.lr * 0.5 * (1 + std::cos(M_PI * (step - warm) / std::max(1, o.steps - warm)));
    SetLr(opt, lr);
    opt.zero_grad();
    torch::Tensor known = x0;
    for (int b = 0; b < o.batch; ++b) {
      if (seen[b].cells.empty()) continue;
      if (known.is_same(x0)) known = x0.clone();
      known[b] = EncodePlans({&seen[b]}, config.classes)[0];
    }
    const torch::Tensor cond = Condition(known, mask, o.batch, config.classes, config.size);
    // known_weight < 1 gives the observed cells (copied through the
    // conditioning) less of the loss; 1, the shipped setting, is plain mean
    // cross-entropy (0.1 with a 15% procgen share gave 2-5 points less).
    const torch::Tensor logits = net->forward(xt, t, cond);
    torch::Tensor loss;
    if (o.known_weight == 1.0) {
      loss = torch::nn::functional::cross_entropy(logits, target);
    } else {
      const torch::Tensor per_cell = torch::nn::functional::cross_entropy(
          logits, target, torch::nn::functional::CrossEntropyFuncOptions().reduction(torch::kNone));
      const torch::Tensor weight = 1.0 - (1.0 - o.known_weight) * mask.squeeze(1);
      loss = (per_cell * weight).sum() / weight.sum();
    }
    loss.backward();
    torch::nn::utils::clip_grad_norm_(net->parameters(), o.clip);
    opt.step();
    {
      torch::NoGradGuard no_grad;
      // Early on the average follows closely (as in the usual warm-up of EMA decay).
      const double d = std::min(o.ema, (1.0 + step) / (10.0 + step));
      for (size_t i = 0; i < params.size(); ++i) ema_params[i].mul_(d).add_(params[i], 1 - d);
    }
    window += loss.item<double>();
    ++in_window;
    if (step % o.log_every == 0 || step == o.steps) {
      LossPoint p;
      p.step = step;
      p.loss = window / in_window;
      p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      result.curve.push_back(p);
      char line[160];
      std::snprintf(line, sizeof line, "diffusion step %d/%d loss %.4f lr %.2e (%.1f s)", step, o.steps, p.loss, lr,
                    p.seconds);
      log(line);
      window = 0.0;
      in_window = 0;
    }
  }
  ema->eval();
  result.model = std::move(ema_model);
  return result;
}

}  // namespace zsn::agent::diffusion
