// The "openai" backend: any OpenAI-compatible chat-completions endpoint
// (Doubao's Ark API, which the paper used, OpenAI, vLLM, Ollama, llama.cpp's
// server) over libcurl. The request is the rendered prompt (agent/reasoning/
// prompts.h) with the pictures as base64 PNG data URLs; the reply is read
// strictly (JSON).
//
// It never hangs and never throws for a failure of the endpoint: each attempt
// has a timeout; a transport error, a timeout, HTTP 429 or 5xx is retried
// with exponential backoff (at most max_retries times); any other HTTP error
// fails at once; a malformed reply gets one repair request, then fails. A
// failed reply carries the status ("timeout", "http 429", "malformed reply:
// not JSON"); the registry's fallback then answers with the embedded reasoner.
// The API key is read from the environment variable *named* in the config and
// sent only in the Authorization header: it is never logged, never in a
// status, never in a cache or results file.
#pragma once

#include <memory>
#include <string>

#include "agent/reasoning/prompts.h"
#include "agent/reasoning/reasoner.h"

namespace zsn::agent::reasoning {

struct OpenAiConfig {
  std::string base_url;          // up to and without "/chat/completions": "http://127.0.0.1:8080/v1"
  std::string model;             // "doubao-vision-pro-32k", "gpt-4o", "qwen2.5-vl"
  double temperature = 0.0;
  int max_tokens = 300;
  std::string api_key_env;       // the NAME of the variable with the key ("": send none)
  double timeout_s = 30.0;       // per attempt (connect + transfer)
  int max_retries = 3;           // further attempts after a retryable failure
  double backoff_s = 1.0;        // the first wait before a retry; doubles each time (at most 30 s)
  bool images = true;            // send the pictures (a text-only model: 0)
  std::string prompts = kPromptsDir;
};

class OpenAiReasoner final : public Reasoner {
 public:
  // Errors (zsn::Error) for an empty base_url or model, or a key variable
  // that is named but not set (the message names the variable, not a value).
  static std::unique_ptr<OpenAiReasoner> Make(const OpenAiConfig& config);
  ~OpenAiReasoner() override;
  Reply Ask(const Request& request) override;
  std::string name() const override { return "openai:" + config_.model; }
  bool wants_pictures() const override { return config_.images; }

 private:
  OpenAiReasoner(const OpenAiConfig& config, std::string key);
  struct Exchange;
  Exchange Post(const std::string& body) const;

  OpenAiConfig config_;
  std::string key_;
  PromptSet prompts_;
};

// Base64 (RFC 4648, with padding) of bytes: the PNG data URLs.
std::string Base64(const std::vector<unsigned char>& bytes);

}  // namespace zsn::agent::reasoning
