#include "agent/reasoning/cache.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/log.h"

namespace zsn::agent::reasoning {

using nlohmann::json;

struct CachedReasoner::Store {
  std::mutex mutex;
  std::map<std::string, json> entries;
  FILE* file = nullptr;
  ~Store() {
    if (file) std::fclose(file);
  }
};

namespace {

uint64_t Fnv1a(uint64_t h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::shared_ptr<CachedReasoner::Store> OpenStore(const std::string& path) {
  static std::mutex mutex;
  static std::map<std::string, std::weak_ptr<CachedReasoner::Store>> open;
  std::lock_guard<std::mutex> lock(mutex);
  const std::string canonical = std::filesystem::weakly_canonical(path).string();
  if (auto s = open[canonical].lock()) return s;
  auto store = std::make_shared<CachedReasoner::Store>();
  std::vector<std::string> lines;
  bool cut = false;
  if (std::filesystem::exists(path)) {
    std::ifstream in(path, std::ios::binary);
    std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    size_t at = 0;
    while (at < content.size()) {
      const size_t nl = content.find('\n', at);
      if (nl == std::string::npos) {
        cut = true;  // a last line cut short by a crash
        break;
      }
      lines.push_back(content.substr(at, nl - at));
      at = nl + 1;
    }
    if (cut) {
      std::filesystem::resize_file(path, at);
      Log("reasoning")->warn("{}: dropped a last line cut short", path);
    }
  } else {
    const std::filesystem::path dir = std::filesystem::path(path).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
  }
  for (size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    json j;
    try {
      j = json::parse(lines[i]);
    } catch (const json::exception&) {
      throw FormatError(path + ":" + std::to_string(i + 1) + ": not JSON");
    }
    if (!j.is_object() || !j.contains("key") || !j["key"].is_string() || !j.contains("reply") || !j["reply"].is_object()) {
      throw FormatError(path + ":" + std::to_string(i + 1) + ": wanted an object with \"key\" and \"reply\"");
    }
    store->entries[j["key"].get<std::string>()] = j;
  }
  store->file = std::fopen(path.c_str(), "ab");
  if (!store->file) throw IoError(path + ": cannot open the response cache for appending");
  open[canonical] = store;
  return store;
}

Reply FromEntry(const json& e, const std::string& where) {
  Reply r;
  try {
    for (const json& x : e.at("reply").at("ranked")) {
      r.ranked.push_back({x.at("id").get<int>(), x.at("score").get<double>(), x.value("chance", -1.0)});
    }
    r.reason = e.at("reply").value("reason", "");
    r.failed = e.value("failed", false);
    r.status = e.value("status", "");
    r.prompt_tokens = e.value("prompt_tokens", 0);
    r.completion_tokens = e.value("completion_tokens", 0);
  } catch (const json::exception& ex) {
    throw FormatError(where + ": a cached reply does not read (" + ex.what() + ")");
  }
  return r;
}

}  // namespace

CacheMode CacheModeFromName(const std::string& name) {
  if (name == "record") return CacheMode::kRecord;
  if (name == "replay") return CacheMode::kReplay;
  if (name == "replay-only") return CacheMode::kReplayOnly;
  throw Error("unknown cache mode \"" + name + "\" (known: record, replay, replay-only)");
}

std::unique_ptr<CachedReasoner> CachedReasoner::Make(std::unique_ptr<Reasoner> inner, const CacheConfig& config) {
  if (config.path.empty()) throw Error("response cache: no file given");
  return std::unique_ptr<CachedReasoner>(new CachedReasoner(std::move(inner), config, OpenStore(config.path)));
}

CachedReasoner::CachedReasoner(std::unique_ptr<Reasoner> inner, const CacheConfig& config, std::shared_ptr<Store> store)
    : inner_(std::move(inner)), config_(config), prompts_(PromptSet::Load(config.prompts)), store_(std::move(store)) {}

std::string CachedReasoner::Key(const Request& request) const { return Key(request, RenderPrompt(prompts_, request)); }

std::string CachedReasoner::Key(const Request& request, const std::string& user) const {
  const std::string backend = inner_->name();
  uint64_t a = 0xcbf29ce484222325ULL, b = 0x84222325cbf29ce4ULL;
  auto add = [&](const void* data, size_t n) {
    const uint64_t len = n;
    a = Fnv1a(Fnv1a(a, &len, sizeof len), data, n);
    b = Fnv1a(Fnv1a(b ^ 0x5bd1e995ULL, data, n), &len, sizeof len);
  };
  add(backend.data(), backend.size());
  add(prompts_.system.data(), prompts_.system.size());
  add(user.data(), user.size());
  for (const Picture& p : request.pictures) {
    add(p.name.data(), p.name.size());
    add(p.png.data(), p.png.size());
  }
  char buf[40];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(a), static_cast<unsigned long long>(b));
  return buf;
}

Reply CachedReasoner::Ask(const Request& request) {
  const std::string prompt = RenderPrompt(prompts_, request);
  const std::string key = Key(request, prompt);
  if (config_.mode != CacheMode::kRecord) {
    std::lock_guard<std::mutex> lock(store_->mutex);
    const auto it = store_->entries.find(key);
    if (it != store_->entries.end()) {
      Reply r = FromEntry(it->second, config_.path);
      r.cache_hit = true;
      return r;
    }
  }
  if (config_.mode == CacheMode::kReplayOnly) {
    Reply r;
    r.failed = true;
    r.status = "cache miss";
    return r;
  }
  const Reply r = inner_->Ask(request);
  json ranked = json::array();
  for (const Ranked& x : r.ranked) {
    json y = {{"id", x.id}, {"score", x.score}};
    if (x.chance >= 0.0) y["chance"] = x.chance;  // entries of older builds have none: read as none
    ranked.push_back(std::move(y));
  }
  const json entry = {{"key", key},
                      {"backend", inner_->name()},
                      {"question", QuestionName(request.question)},
                      {"prompt", prompt},
                      {"reply", {{"ranked", ranked}, {"reason", r.reason}}},
                      {"failed", r.failed},
                      {"status", r.status},
                      {"prompt_tokens", r.prompt_tokens},
                      {"completion_tokens", r.completion_tokens}};
  const std::string line = entry.dump() + "\n";
  std::lock_guard<std::mutex> lock(store_->mutex);
  store_->entries[key] = entry;
  if (std::fwrite(line.data(), 1, line.size(), store_->file) != line.size() || std::fflush(store_->file) != 0) {
    throw IoError(config_.path + ": cannot append to the response cache");
  }
  return r;
}

}  // namespace zsn::agent::reasoning
