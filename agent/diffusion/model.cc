#include "agent/diffusion/model.h"

#include "core/shipped.h"

#include <ATen/CPUGeneratorImpl.h>
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>

#include <nlohmann/json.hpp>

#include "agent/diffusion/unet.h"
#include "agent/sbert/safetensors.h"
#include "core/file_io.h"
#include "core/error.h"

namespace zsn::agent::diffusion {
namespace fs = std::filesystem;
namespace F = torch::nn::functional;

namespace {

int Groups(int channels) {
  for (int g : {8, 4, 2}) {
    if (channels % g == 0) return g;
  }
  return 1;
}

torch::nn::Conv2d Conv(int in, int out, int kernel, int stride = 1) {
  return torch::nn::Conv2d(torch::nn::Conv2dOptions(in, out, kernel).stride(stride).padding(kernel / 2));
}

torch::Tensor TimeFeatures(const torch::Tensor& t, int dim, int timesteps) {
  const int half = dim / 2;
  const torch::Tensor freqs =
      torch::exp(-std::log(10000.0) * torch::arange(half, torch::kFloat) / static_cast<double>(half));
  const torch::Tensor a = (t.to(torch::kFloat) * (1000.0 / timesteps)).unsqueeze(1) * freqs.unsqueeze(0);
  return torch::cat({torch::sin(a), torch::cos(a)}, 1);
}

}  // namespace

ResBlockImpl::ResBlockImpl(int in, int out, int temb) {
  norm1 = register_module("norm1", torch::nn::GroupNorm(Groups(in), in));
  conv1 = register_module("conv1", Conv(in, out, 3));
  time = register_module("time", torch::nn::Linear(temb, out));
  norm2 = register_module("norm2", torch::nn::GroupNorm(Groups(out), out));
  conv2 = register_module("conv2", Conv(out, out, 3));
  if (in != out) skip = register_module("skip", Conv(in, out, 1));
}

torch::Tensor ResBlockImpl::forward(const torch::Tensor& x, const torch::Tensor& temb) {
  torch::Tensor h = conv1(F::silu(norm1(x)));
  h = h + time(temb).unsqueeze(-1).unsqueeze(-1);
  h = conv2(F::silu(norm2(h)));
  return h + (skip ? skip(x) : x);
}

UNetImpl::UNetImpl(const ModelConfig& c) : config(c) {
  if (c.mults.empty() || c.base_channels <= 0 || c.classes <= 0 || c.timesteps <= 0) {
    throw FormatError("diffusion model config: base_channels, classes, timesteps must be > 0 and mults non-empty");
  }
  const int levels = static_cast<int>(c.mults.size());
  if (c.patch < 1 || c.size % (c.patch << (levels - 1)) != 0) {
    throw FormatError("diffusion model config: size " + std::to_string(c.size) + " is not divisible by the patch " +
                      std::to_string(c.patch) + " halved " + std::to_string(levels - 1) + " times");
  }
  temb_dim = 8 * c.base_channels;
  time1 = register_module("time1", torch::nn::Linear(2 * c.base_channels, temb_dim));
  time2 = register_module("time2", torch::nn::Linear(temb_dim, temb_dim));
  std::vector<int> ch;
  for (int m : c.mults) ch.push_back(c.base_channels * m);
  const int in_channels = c.conditional ? 2 * c.classes + 1 : c.classes;
  in = register_module("in", Conv(in_channels * c.patch * c.patch, ch[0], 3));
  int prev = ch[0];
  for (int l = 0; l < levels; ++l) {
    down_blocks->push_back(ResBlock(prev, ch[l], temb_dim));
    prev = ch[l];
    if (l + 1 < levels) downsamples->push_back(Conv(ch[l], ch[l], 3, 2));
  }
  register_module("down_blocks", down_blocks);
  register_module("downsamples", downsamples);
  mid1 = register_module("mid1", ResBlock(prev, prev, temb_dim));
  mid2 = register_module("mid2", ResBlock(prev, prev, temb_dim));
  for (int l = levels - 1; l >= 0; --l) {
    up_blocks->push_back(ResBlock(prev + ch[l], ch[l], temb_dim));
    prev = ch[l];
    if (l > 0) upsamples->push_back(Conv(ch[l], ch[l], 3));
  }
  register_module("up_blocks", up_blocks);
  register_module("upsamples", upsamples);
  out_norm = register_module("out_norm", torch::nn::GroupNorm(Groups(ch[0]), ch[0]));
  out = register_module("out", Conv(ch[0], c.classes * c.patch * c.patch, 3));
}

torch::Tensor Condition(const torch::Tensor& known, const torch::Tensor& mask, int64_t batch, int classes, int size) {
  if (!known.defined()) return torch::zeros({batch, classes + 1, size, size}, torch::kFloat);
  return torch::cat({known * mask, mask}, 1).expand({batch, classes + 1, size, size});
}

torch::Tensor UNetImpl::forward(const torch::Tensor& x, const torch::Tensor& t, const torch::Tensor& cond) {
  const torch::Tensor temb = time2(F::silu(time1(TimeFeatures(t, 2 * config.base_channels, config.timesteps))));
  const int levels = static_cast<int>(config.mults.size());
  std::vector<torch::Tensor> skips;
  const torch::Tensor input = config.conditional ? torch::cat({x, cond}, 1) : x;
  torch::Tensor h = in(config.patch > 1 ? F::pixel_unshuffle(input, config.patch) : input);
  for (int l = 0; l < levels; ++l) {
    h = down_blocks[l]->as<ResBlockImpl>()->forward(h, temb);
    skips.push_back(h);
    if (l + 1 < levels) h = downsamples[l]->as<torch::nn::Conv2dImpl>()->forward(h);
  }
  h = mid2(mid1(h, temb), temb);
  for (int i = 0; i < levels; ++i) {
    const int l = levels - 1 - i;
    h = up_blocks[i]->as<ResBlockImpl>()->forward(torch::cat({h, skips[l]}, 1), temb);
    if (l > 0) {
      h = F::interpolate(h, F::InterpolateFuncOptions().scale_factor(std::vector<double>{2.0, 2.0}).mode(torch::kNearest));
      h = upsamples[i]->as<torch::nn::Conv2dImpl>()->forward(h);
    }
  }
  h = out(F::silu(out_norm(h)));
  return config.patch > 1 ? F::pixel_shuffle(h, config.patch) : h;
}

double AlphaBar(double t, int timesteps) {
  if (t < 0) return 1.0;
  constexpr double s = 0.008;
  auto f = [&](double u) {
    const double c = std::cos((u / timesteps + s) / (1 + s) * M_PI / 2);
    return c * c;
  };
  return std::clamp(f(t + 1) / f(0), 1e-4, 1.0);
}

torch::Tensor EncodePlans(const std::vector<const PlanGrid*>& grids, int classes) {
  const int64_t b = static_cast<int64_t>(grids.size());
  const int64_t n = grids.empty() ? 0 : grids[0]->size;
  torch::Tensor idx = torch::empty({b, n, n}, torch::kLong);
  auto a = idx.accessor<int64_t, 3>();
  for (int64_t i = 0; i < b; ++i) {
    for (int64_t r = 0; r < n; ++r) {
      for (int64_t c = 0; c < n; ++c) {
        const uint8_t v = grids[i]->at(static_cast<int>(r), static_cast<int>(c));
        a[i][r][c] = v < classes ? v : 0;
      }
    }
  }
  return F::one_hot(idx, classes).permute({0, 3, 1, 2}).to(torch::kFloat) * 2.0 - 1.0;
}

DiffusionModel::DiffusionModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
DiffusionModel::~DiffusionModel() = default;

const ModelConfig& DiffusionModel::config() const { return impl_->net->config; }

int64_t DiffusionModel::parameters() const {
  int64_t n = 0;
  for (const torch::Tensor& p : impl_->net->parameters()) n += p.numel();
  return n;
}

std::unique_ptr<DiffusionModel> DiffusionModel::Create(const ModelConfig& config, uint64_t seed) {
  torch::manual_seed(seed);
  auto impl = std::make_unique<Impl>();
  impl->net = UNet(config);
  return std::unique_ptr<DiffusionModel>(new DiffusionModel(std::move(impl)));
}

namespace {

nlohmann::json ConfigJson(const ModelConfig& c) {
  return {{"model_type", "zsn-floorplan-ddpm"}, {"size", c.size},         {"classes", c.classes},
          {"cell", c.cell}, {"patch", c.patch}, {"base_channels", c.base_channels}, {"mults", c.mults},
          {"timesteps", c.timesteps},           {"parameterization", "x0-logits"},  {"schedule", "cosine"},
          {"conditional", c.conditional}};
}

ModelConfig ConfigFromJson(const nlohmann::json& j, const std::string& where) {
  ModelConfig c;
  try {
    if (j.value("model_type", std::string()) != "zsn-floorplan-ddpm") {
      throw FormatError(where + ": model_type is not zsn-floorplan-ddpm");
    }
    c.size = j.at("size").get<int>();
    c.classes = j.at("classes").get<int>();
    c.cell = j.at("cell").get<double>();
    c.patch = j.at("patch").get<int>();
    c.base_channels = j.at("base_channels").get<int>();
    c.mults = j.at("mults").get<std::vector<int>>();
    c.timesteps = j.at("timesteps").get<int>();
    c.conditional = j.at("conditional").get<bool>();
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(where + ": " + e.what());
  }
  return c;
}

}  // namespace

std::unique_ptr<DiffusionModel> DiffusionModel::Load(const std::string& asked) {
  const std::string dir = api::ShippedPath(asked);
  const fs::path d(dir);
  if (!fs::is_directory(d)) throw IoError(dir + ": not a model directory (config.json, model.safetensors)");
  const std::string config_path = (d / "config.json").string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(api::ReadFile(config_path));
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(config_path + ": " + e.what());
  }
  const ModelConfig config = ConfigFromJson(j, config_path);
  if (config.classes != kNumClasses) {
    throw FormatError(config_path + ": " + std::to_string(config.classes) + " classes, this build has " +
                      std::to_string(kNumClasses));
  }
  std::unique_ptr<DiffusionModel> m = Create(config, 0);
  const std::string weights = (d / "model.safetensors").string();
  const sbert::TensorMap tensors = sbert::ReadSafetensors(weights);
  torch::NoGradGuard no_grad;
  size_t used = 0;
  for (auto& item : m->impl_->net->named_parameters()) {
    const std::string& name = item.key();
    torch::Tensor& param = item.value();
    const auto it = tensors.find(name);
    if (it == tensors.end()) throw FormatError(weights + ": missing tensor " + name);
    const sbert::HostTensor& h = it->second;
    if (h.shape != param.sizes().vec()) {
      throw FormatError(weights + ": tensor " + name + " has the wrong shape for config.json");
    }
    param.copy_(torch::from_blob(const_cast<float*>(h.data.data()), param.sizes(), torch::kFloat));
    ++used;
  }
  if (used != tensors.size()) {
    for (const auto& [name, h] : tensors) {
      if (!m->impl_->net->named_parameters().contains(name)) throw FormatError(weights + ": unexpected tensor " + name);
    }
  }
  m->impl_->net->eval();
  return m;
}

void DiffusionModel::Save(const std::string& dir, const std::map<std::string, std::string>& metadata) const {
  fs::create_directories(dir);
  sbert::TensorMap tensors;
  for (const auto& item : impl_->net->named_parameters()) {
    const std::string& name = item.key();
    const torch::Tensor c = item.value().detach().contiguous().to(torch::kFloat);
    sbert::HostTensor h;
    h.shape = c.sizes().vec();
    h.data.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    tensors[name] = std::move(h);
  }
  std::map<std::string, std::string> meta = metadata;
  meta["format"] = "pt";
  sbert::WriteSafetensors((fs::path(dir) / "model.safetensors").string(), tensors, meta);
  api::WriteFileAtomic((fs::path(dir) / "config.json").string(), ConfigJson(config()).dump(1) + "\n");
}

void SetDiffusionThreads(int threads) { torch::set_num_threads(std::max(1, threads)); }

namespace {

// RePaint over DDIM. `known` is (1, C, H, W) in {-1, +1} and `mask` (1, 1, H, W)
// 1 where observed; both undefined for unconditional sampling. Returns the
// final class probabilities (B, C, H, W).
torch::Tensor RunSampler(const DiffusionModel& model, const torch::Tensor& known, const torch::Tensor& mask,
                         const SamplerOptions& o) {
  const ModelConfig& c = model.config();
  if (o.steps < 1 || o.samples < 1 || o.resample < 1) {
    throw Error("diffusion sampler: steps, samples and resample must be >= 1");
  }
  const int steps = std::min(o.steps, c.timesteps);
  UNet net = model.impl().net;
  net->eval();
  torch::NoGradGuard no_grad;
  at::Generator gen = at::detail::createCPUGenerator(o.seed);
  const std::vector<int64_t> shape = {o.samples, c.classes, c.size, c.size};
  auto noise = [&] { return at::randn(shape, gen, torch::kFloat); };
  const bool conditional = known.defined();
  const torch::Tensor cond = Condition(o.condition ? known : torch::Tensor(), mask, o.samples, c.classes, c.size);
  // Noise level of step i (1..steps); level 0 is the clean plan.
  auto level = [&](int i) { return i == 0 ? -1 : static_cast<int>((static_cast<int64_t>(i) * c.timesteps) / steps) - 1; };
  auto noised_known = [&](double ab) { return std::sqrt(ab) * known + std::sqrt(1 - ab) * noise(); };
  torch::Tensor x = noise();
  const bool replace = conditional && o.replace_known;
  if (replace) x = mask * noised_known(AlphaBar(level(steps), c.timesteps)) + (1 - mask) * x;
  torch::Tensor probs;
  for (int i = steps; i >= 1; --i) {
    const double ab = AlphaBar(level(i), c.timesteps), ab_prev = AlphaBar(level(i - 1), c.timesteps);
    for (int u = 0; u < o.resample; ++u) {
      const torch::Tensor t = torch::full({o.samples}, level(i), torch::kLong);
      probs = torch::softmax(net->forward(x, t, cond), 1);
      const torch::Tensor x0 = probs * 2.0 - 1.0;
      const torch::Tensor eps = (x - std::sqrt(ab) * x0) / std::sqrt(1 - ab);
      torch::Tensor prev = std::sqrt(ab_prev) * x0 + std::sqrt(1 - ab_prev) * eps;
      if (replace) prev = mask * noised_known(ab_prev) + (1 - mask) * prev;
      if (u + 1 < o.resample && i > 1) {
        // Jump back up one step: q(x_t | x_{t-1}).
        const double a = ab / ab_prev;
        x = std::sqrt(a) * prev + std::sqrt(1 - a) * noise();
      } else {
        x = prev;
        break;
      }
    }
  }
  return probs;
}

class DiffusionInpainter : public Inpainter {
 public:
  DiffusionInpainter(std::shared_ptr<const DiffusionModel> model, const SamplerOptions& o, std::string name)
      : model_(std::move(model)), options_(o), name_(std::move(name)) {
    if (!model_) throw Error("diffusion inpainter: no model");
  }
  std::string name() const override { return name_; }
  RoomPrediction Inpaint(const PlanGrid& obs) const override {
    const ModelConfig& c = model_->config();
    CheckGrid(obs, c.size, /*allow_unknown=*/true, "diffusion inpainter: observed plan " + obs.name);
    std::array<double, kNumRooms> uniform;
    uniform.fill(1.0 / kNumRooms);
    RoomPrediction out = StartPrediction(obs, uniform);
    int unknown = 0;
    for (uint8_t v : obs.cells) unknown += v == kUnknown;
    if (unknown == 0) return out;
    torch::Tensor known = EncodePlans({&obs}, c.classes);
    torch::Tensor mask = torch::empty({1, 1, c.size, c.size}, torch::kFloat);
    float* m = mask.data_ptr<float>();
    for (size_t i = 0; i < obs.cells.size(); ++i) m[i] = obs.cells[i] == kUnknown ? 0.0f : 1.0f;
    if (unknown == static_cast<int>(obs.cells.size())) known = torch::Tensor(), mask = torch::Tensor();
    const torch::Tensor probs = RunSampler(*model_, known, mask, options_);
    // Average the samples, keep the room types, renormalise.
    const torch::Tensor room = probs.mean(0).slice(0, 0, kNumRooms).permute({1, 2, 0}).contiguous();
    const torch::Tensor floor = room.sum(2).contiguous();
    const torch::Tensor norm = room / room.sum(2, true).clamp_min(1e-12);
    const float* p = norm.data_ptr<float>();
    const float* f = floor.data_ptr<float>();
    out.floor.assign(obs.cells.size(), 0.0f);
    out.model.assign(p, p + obs.cells.size() * kNumRooms);
    out.model_floor.assign(f, f + obs.cells.size());
    for (size_t i = 0; i < obs.cells.size(); ++i) {
      out.floor[i] = IsRoom(obs.cells[i]) ? 1.0f : obs.cells[i] == kUnknown ? f[i] : 0.0f;
      if (obs.cells[i] != kUnknown) continue;
      float* q = out.at(static_cast<int>(i));
      std::copy(p + i * kNumRooms, p + (i + 1) * kNumRooms, q);
      out.confidence[i] = *std::max_element(q, q + kNumRooms);
    }
    return out;
  }

 private:
  std::shared_ptr<const DiffusionModel> model_;
  SamplerOptions options_;
  std::string name_;
};

}  // namespace

static void KeepLargeBuffers() {
  // The sampler allocates and frees tensors of tens of MB at every step; with
  // glibc's defaults each comes from a fresh mmap and is page-faulted in again
  // (measured: one inpainting 1.00-1.06 s, 0.65-0.68 s with large blocks kept on
  // the heap). Raised once per process.
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 512 << 20);
    mallopt(M_TRIM_THRESHOLD, 1024 << 20);
  });
}

std::unique_ptr<Inpainter> MakeDiffusionInpainter(std::shared_ptr<const DiffusionModel> model,
                                                  const SamplerOptions& options) {
  KeepLargeBuffers();
  return std::make_unique<DiffusionInpainter>(std::move(model), options, "diffusion");
}

std::unique_ptr<Inpainter> MakeRepaintOnlyInpainter(std::shared_ptr<const DiffusionModel> model,
                                                    const SamplerOptions& options) {
  KeepLargeBuffers();
  SamplerOptions o = options;
  o.condition = false;
  return std::make_unique<DiffusionInpainter>(std::move(model), o, "diffusion-repaint-only");
}

std::vector<PlanGrid> SamplePlans(const DiffusionModel& model, const SamplerOptions& options) {
  const ModelConfig& c = model.config();
  const torch::Tensor probs = RunSampler(model, torch::Tensor(), torch::Tensor(), options);
  const torch::Tensor cls = probs.argmax(1).to(torch::kLong).contiguous();
  std::vector<PlanGrid> out;
  for (int s = 0; s < options.samples; ++s) {
    PlanGrid g(c.size, kOutside, c.cell);
    const int64_t* v = cls[s].data_ptr<int64_t>();
    for (size_t i = 0; i < g.cells.size(); ++i) g.cells[i] = static_cast<uint8_t>(v[i]);
    g.name = "sample-" + std::to_string(s);
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace zsn::agent::diffusion
