#include "agent/reasoning/openai.h"

#include <chrono>
#include <cstdlib>
#include <thread>

#include <curl/curl.h>
#include <nlohmann/json.hpp>

#include "agent/reasoning/registry.h"
#include "core/error.h"
#include "core/log.h"

namespace zsn::agent::reasoning {
namespace {

using nlohmann::json;

size_t Collect(char* data, size_t size, size_t n, void* out) {
  static_cast<std::string*>(out)->append(data, size * n);
  return size * n;
}

void CurlOnce() {
  static const CURLcode init = curl_global_init(CURL_GLOBAL_DEFAULT);
  (void)init;
}

}  // namespace

std::string Base64(const std::vector<unsigned char>& bytes) {
  static const char* const kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t v = (static_cast<uint32_t>(bytes[i]) << 16) |
                       (i + 1 < bytes.size() ? static_cast<uint32_t>(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? static_cast<uint32_t>(bytes[i + 2]) : 0);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[v & 63] : '=';
  }
  return out;
}

struct OpenAiReasoner::Exchange {
  long http = 0;           // 0: no HTTP answer (transport error)
  bool timed_out = false;
  std::string error;       // curl's message for a transport error
  std::string body;
};

std::unique_ptr<OpenAiReasoner> OpenAiReasoner::Make(const OpenAiConfig& config) {
  if (config.base_url.empty()) throw Error("openai reasoner: llm_base_url is empty");
  if (config.model.empty()) throw Error("openai reasoner: llm_model is empty");
  if (!(config.timeout_s > 0.0)) throw Error("openai reasoner: llm_timeout_s must be > 0");
  if (config.max_retries < 0) throw Error("openai reasoner: llm_retries must be >= 0");
  std::string key;
  if (!config.api_key_env.empty()) {
    const char* v = std::getenv(config.api_key_env.c_str());
    if (!v || !*v) throw Error("openai reasoner: the environment variable " + config.api_key_env +
                               " (llm_api_key_env) is not set");
    key = v;
  }
  CurlOnce();
  return std::unique_ptr<OpenAiReasoner>(new OpenAiReasoner(config, std::move(key)));
}

OpenAiReasoner::OpenAiReasoner(const OpenAiConfig& config, std::string key)
    : config_(config), key_(std::move(key)), prompts_(PromptSet::Load(config.prompts)) {}

OpenAiReasoner::~OpenAiReasoner() = default;

OpenAiReasoner::Exchange OpenAiReasoner::Post(const std::string& body) const {
  Exchange x;
  CURL* curl = curl_easy_init();
  if (!curl) {
    x.error = "curl_easy_init failed";
    return x;
  }
  std::string url = config_.base_url;
  while (!url.empty() && url.back() == '/') url.pop_back();
  url += "/chat/completions";
  curl_slist* headers = curl_slist_append(nullptr, "Content-Type: application/json");
  if (!key_.empty()) headers = curl_slist_append(headers, ("Authorization: Bearer " + key_).c_str());
  char error[CURL_ERROR_SIZE] = {0};
  curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
  curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
  curl_easy_setopt(curl, CURLOPT_POST, 1L);
  curl_easy_setopt(curl, CURLOPT_POSTFIELDS, body.data());
  curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body.size()));
  curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, Collect);
  curl_easy_setopt(curl, CURLOPT_WRITEDATA, &x.body);
  curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, static_cast<long>(config_.timeout_s * 1000.0));
  curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, static_cast<long>(config_.timeout_s * 1000.0));
  curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);  // worker threads: no SIGALRM for timeouts
  curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, error);
  const CURLcode rc = curl_easy_perform(curl);
  if (rc == CURLE_OK) {
    curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &x.http);
  } else {
    x.timed_out = rc == CURLE_OPERATION_TIMEDOUT;
    x.error = error[0] ? error : curl_easy_strerror(rc);
  }
  curl_slist_free_all(headers);
  curl_easy_cleanup(curl);
  return x;
}

Reply OpenAiReasoner::Ask(const Request& request) {
  const auto log = Log("reasoning");
  json user = json::array();
  user.push_back({{"type", "text"}, {"text", RenderPrompt(prompts_, request)}});
  if (config_.images) {
    for (const Picture& p : request.pictures) {
      user.push_back({{"type", "image_url"}, {"image_url", {{"url", "data:image/png;base64," + Base64(p.png)}}}});
    }
  }
  json messages = json::array({{{"role", "system"}, {"content", prompts_.system}}, {{"role", "user"}, {"content", user}}});
  Reply reply;
  bool repaired = false;
  int attempt = 0;
  double wait = config_.backoff_s;
  while (true) {
    const json body = {{"model", config_.model},
                       {"temperature", config_.temperature},
                       {"max_tokens", config_.max_tokens},
                       {"messages", messages}};
    const Exchange x = Post(body.dump());
    std::string failure;
    bool retryable = false;
    if (x.http == 0) {
      failure = x.timed_out ? "timeout" : "no answer: " + x.error;
      retryable = true;
    } else if (x.http == 429 || x.http >= 500) {
      failure = "http " + std::to_string(x.http);
      retryable = true;
    } else if (x.http != 200) {
      failure = "http " + std::to_string(x.http);
    }
    if (!failure.empty()) {
      if (retryable && attempt < config_.max_retries) {
        ++attempt;
        log->debug("{} ({}): retry {} of {} in {:.2f} s", name(), failure, attempt, config_.max_retries, wait);
        std::this_thread::sleep_for(std::chrono::duration<double>(wait));
        wait = std::min(30.0, 2.0 * wait);
        continue;
      }
      reply.failed = true;
      reply.status = failure;
      return reply;
    }
    // An answer: the message text, then the strict reading.
    std::string content, error;
    try {
      const json j = json::parse(x.body);
      if (j.contains("usage") && j["usage"].is_object()) {
        reply.prompt_tokens += j["usage"].value("prompt_tokens", 0);
        reply.completion_tokens += j["usage"].value("completion_tokens", 0);
      }
      content = j.at("choices").at(0).at("message").at("content").get<std::string>();
    } catch (const json::exception&) {
      error = "the response is not a chat completion";
    }
    if (error.empty()) {
      if (std::optional<Reply> parsed = ParseReply(content, request, &error)) {
        parsed->prompt_tokens = reply.prompt_tokens;
        parsed->completion_tokens = reply.completion_tokens;
        return *parsed;
      }
    }
    if (repaired) {
      reply.failed = true;
      reply.status = "malformed reply: " + error;
      return reply;
    }
    // One repair request: the bad answer and what was wrong with it (a body
    // that is no chat completion at all, cut short say: the same request again).
    repaired = true;
    if (content.empty()) continue;
    messages.push_back({{"role", "assistant"}, {"content", content}});
    messages.push_back({{"role", "user"},
                        {"content", "Your reply could not be read (" + error +
                                        "). Answer again with only the JSON object described, using only the listed ids."}});
  }
}


// The backend "openai" (zsn_part in CMakeLists.txt).
void RegisterOpenAiReasoner(BackendRegistry& registry) {
  static const api::ParamTable<OpenAiConfig> table = [] {
    api::ParamTable<OpenAiConfig> t;
    t.Add("prompts", &OpenAiConfig::prompts, "the prompt templates' folder")
        .Add("llm_base_url", &OpenAiConfig::base_url, "openai: the endpoint up to /chat/completions")
        .Add("llm_model", &OpenAiConfig::model, "openai: the model name")
        .Add("llm_temperature", &OpenAiConfig::temperature, "openai: sampling temperature")
        .Add("llm_max_tokens", &OpenAiConfig::max_tokens, "openai: the most tokens of a reply")
        .Add("llm_api_key_env", &OpenAiConfig::api_key_env,
             "openai: the NAME of the environment variable holding the key (never the key)")
        .Add("llm_timeout_s", &OpenAiConfig::timeout_s, "openai: seconds per attempt")
        .Add("llm_retries", &OpenAiConfig::max_retries, "openai: retries after a timeout, 429 or 5xx")
        .Add("llm_backoff_s", &OpenAiConfig::backoff_s, "openai: the first wait before a retry (doubles)")
        .Add("llm_images", &OpenAiConfig::images, "openai: 1 sends the EAM and object pictures");
    return t;
  }();
  registry.Add({"openai", "an OpenAI-compatible chat endpoint (a multimodal LLM: the paper's MLLM), with the pictures",
                table.Specs(),
                [](const api::Params& p) -> std::unique_ptr<Reasoner> { return OpenAiReasoner::Make(table.Bind(p)); },
                true});
}

}  // namespace zsn::agent::reasoning
