#include "agent/eam/visual_room.h"

#include "core/shipped.h"

#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>

#include <opencv2/imgproc.hpp>

#include "agent/eam/room_classifiers.h"
#include "agent/eam/visual_net.h"
#include "agent/sbert/safetensors.h"
#include "core/error.h"
#include "core/file_io.h"

namespace zsn::agent::eam {
namespace fs = std::filesystem;

VisualRoomClassifier::VisualRoomClassifier(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
VisualRoomClassifier::~VisualRoomClassifier() = default;

const VisualRoomConfig& VisualRoomClassifier::config() const { return impl_->config; }

int64_t VisualRoomClassifier::parameters() const {
  int64_t n = 0;
  for (const auto& p : impl_->net->parameters()) n += p.numel();
  return n;
}

std::shared_ptr<VisualRoomClassifier> VisualRoomClassifier::Create(const VisualRoomConfig& config, uint64_t seed) {
  if (config.width < 8 || config.height < 8 || config.channels < 1) throw Error("visual room classifier: input at least 8 x 8, channels >= 1");
  torch::manual_seed(seed);
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  impl->net = VisualNet(config);
  impl->net->eval();
  return std::shared_ptr<VisualRoomClassifier>(new VisualRoomClassifier(std::move(impl)));
}

std::shared_ptr<VisualRoomClassifier> VisualRoomClassifier::Load(const std::string& asked) {
  const std::string dir = api::ShippedPath(asked);
  const std::string config_path = (fs::path(dir) / "config.json").string();
  VisualRoomConfig c;
  try {
    const nlohmann::json j = nlohmann::json::parse(api::ReadFile(config_path));
    c.width = j.at("width").get<int>();
    c.height = j.at("height").get<int>();
    c.channels = j.at("channels").get<int>();
    if (j.at("rooms").get<int>() != api::kNumRoomTypes) throw FormatError(config_path + ": \"rooms\" differs from this build's room types");
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(config_path + ": " + e.what());
  }
  std::shared_ptr<VisualRoomClassifier> m = Create(c, 0);
  const std::string weights = (fs::path(dir) / "model.safetensors").string();
  const sbert::TensorMap tensors = sbert::ReadSafetensors(weights);
  torch::NoGradGuard no_grad;
  size_t used = 0;
  for (auto& item : m->impl_->net->named_parameters()) {
    const auto it = tensors.find(item.key());
    if (it == tensors.end()) throw FormatError(weights + ": missing tensor " + item.key());
    if (it->second.shape != item.value().sizes().vec()) throw FormatError(weights + ": tensor " + item.key() + " has the wrong shape for config.json");
    item.value().copy_(torch::from_blob(const_cast<float*>(it->second.data.data()), item.value().sizes(), torch::kFloat));
    ++used;
  }
  if (used != tensors.size()) throw FormatError(weights + ": tensors that config.json's network does not have");
  m->impl_->net->eval();
  return m;
}

void VisualRoomClassifier::Save(const std::string& dir, const std::map<std::string, std::string>& metadata) const {
  fs::create_directories(dir);
  sbert::TensorMap tensors;
  for (const auto& item : impl_->net->named_parameters()) {
    const torch::Tensor t = item.value().detach().contiguous().to(torch::kFloat);
    sbert::HostTensor h;
    h.shape = t.sizes().vec();
    h.data.assign(t.data_ptr<float>(), t.data_ptr<float>() + t.numel());
    tensors[item.key()] = std::move(h);
  }
  std::map<std::string, std::string> meta = metadata;
  meta["format"] = "pt";
  sbert::WriteSafetensors((fs::path(dir) / "model.safetensors").string(), tensors, meta);
  const nlohmann::ordered_json j = {{"model", "visual-room"},
                                    {"width", impl_->config.width},
                                    {"height", impl_->config.height},
                                    {"channels", impl_->config.channels},
                                    {"rooms", api::kNumRoomTypes}};
  api::WriteFileAtomic((fs::path(dir) / "config.json").string(), j.dump(1) + "\n");
}

std::vector<float> VisualRoomClassifier::Prepare(const api::Image<uint8_t>& rgb, const VisualRoomConfig& c) {
  if (rgb.channels != 3 || rgb.width <= 0 || rgb.height <= 0) throw Error("visual room classifier: an RGB frame is needed");
  const cv::Mat in(rgb.height, rgb.width, CV_8UC3, const_cast<uint8_t*>(rgb.data.data()));
  cv::Mat small;
  cv::resize(in, small, cv::Size(c.width, c.height), 0, 0, cv::INTER_AREA);
  std::vector<float> out(static_cast<size_t>(3) * c.width * c.height);
  for (int y = 0; y < c.height; ++y) {
    const uint8_t* row = small.ptr<uint8_t>(y);
    for (int x = 0; x < c.width; ++x) {
      for (int ch = 0; ch < 3; ++ch) {
        out[(static_cast<size_t>(ch) * c.height + y) * c.width + x] = row[3 * x + ch] / 255.0f;
      }
    }
  }
  return out;
}

std::vector<double> VisualRoomClassifier::Classify(const api::Image<uint8_t>& rgb) const {
  std::vector<float> x = Prepare(rgb, impl_->config);
  torch::NoGradGuard no_grad;
  const torch::Tensor in = torch::from_blob(x.data(), {1, 3, impl_->config.height, impl_->config.width}, torch::kFloat);
  const torch::Tensor p = torch::softmax(impl_->net->forward(in), 1).contiguous();
  const float* q = p.data_ptr<float>();
  return std::vector<double>(q, q + api::kNumRoomTypes);
}


namespace {
class VisualFrameClassifier final : public RoomClassifier {
 public:
  explicit VisualFrameClassifier(std::shared_ptr<const VisualRoomClassifier> net) : net_(std::move(net)) {}
  std::vector<double> Classify(const FrameEvidence& e) const override {
    ZSN_CHECK(e.rgb != nullptr);
    return net_->Classify(*e.rgb);
  }
  bool reads_pixels() const override { return true; }
  std::string name() const override { return "visual"; }

 private:
  std::shared_ptr<const VisualRoomClassifier> net_;
};
}  // namespace

std::shared_ptr<const RoomClassifier> AsRoomClassifier(std::shared_ptr<const VisualRoomClassifier> net) {
  ZSN_CHECK(net != nullptr);
  return std::make_shared<VisualFrameClassifier>(std::move(net));
}

// The room classifier "visual" (zsn_part in CMakeLists.txt).
void RegisterVisualRoomClassifier(ClassifierRegistry& registry) {
  registry.Add({"visual", "GLIP-EAM: a small CNN on the whole RGB frame",
                {{"visual_model", "agent/eam/models/visual_room", "weights of the frame classifier (room_classifier=visual)"}},
                [](const api::Params& p) -> std::shared_ptr<const RoomClassifier> {
                  return AsRoomClassifier(VisualRoomClassifier::Load(p.at("visual_model").text()));
                }});
}

}  // namespace zsn::agent::eam
