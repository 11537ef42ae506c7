#include "agent/policies/reasoner_params.h"

namespace zsn::agent {

std::vector<ParamSpec> ReasonerParams(const std::string& default_backend, const std::string& backend_help) {
  const reasoning::OpenAiConfig o;
  const reasoning::EmbeddedConfig e;
  return {
      {"reasoner", default_backend, backend_help},
      {"commonsense_tables", e.tables, "the embedded reasoner's tables"},
      {"distance_scale", e.distance_scale, "embedded: m at which a candidate's value falls to 1/e (without the region behind frontiers)"},
      {"room_area", e.room_area, "embedded: m^2 of a room type behind a frontier that make 1 - 1/e of a room of it"},
      {"unknown_room_area", e.unknown_room_area, "embedded: m^2 of unknown floor behind a frontier per room"},
      {"unknown_floor", e.unknown_floor, "embedded: the share of unknown area behind a frontier taken to be rooms"},
      {"search_cost", e.search_cost, "embedded: m of looking over a frontier's region once there (the search index's constant)"},
      {"prompts", o.prompts, "the prompt templates' folder"},
      {"reasoner_cache", "", "a response cache file (JSONL; empty: none)"},
      {"reasoner_cache_mode", "replay", "record, replay or replay-only"},
      {"llm_base_url", "", "openai: the endpoint up to /chat/completions"},
      {"llm_model", "", "openai: the model name"},
      {"llm_temperature", o.temperature, "openai: sampling temperature"},
      {"llm_max_tokens", o.max_tokens, "openai: the most tokens of a reply"},
      {"llm_api_key_env", "", "openai: the NAME of the environment variable holding the key (never the key)"},
      {"llm_timeout_s", o.timeout_s, "openai: seconds per attempt"},
      {"llm_retries", o.max_retries, "openai: retries after a timeout, 429 or 5xx"},
      {"llm_backoff_s", o.backoff_s, "openai: the first wait before a retry (doubles)"},
      {"llm_images", 1, "openai: 1 sends the EAM and object pictures"},
  };
}

reasoning::ReasonerConfig ReasonerConfigFrom(const Params& p, const std::vector<ParamSpec>& s) {
  reasoning::ReasonerConfig r;
  r.backend = TextParam(p, s, "reasoner");
  r.embedded.tables = TextParam(p, s, "commonsense_tables");
  r.embedded.distance_scale = Param(p, s, "distance_scale");
  r.embedded.room_area = Param(p, s, "room_area");
  r.embedded.unknown_room_area = Param(p, s, "unknown_room_area");
  r.embedded.unknown_floor = Param(p, s, "unknown_floor");
  r.embedded.search_cost = Param(p, s, "search_cost");
  r.cache = TextParam(p, s, "reasoner_cache");
  r.cache_mode = TextParam(p, s, "reasoner_cache_mode");
  r.openai.base_url = TextParam(p, s, "llm_base_url");
  r.openai.model = TextParam(p, s, "llm_model");
  r.openai.temperature = Param(p, s, "llm_temperature");
  r.openai.max_tokens = static_cast<int>(Param(p, s, "llm_max_tokens"));
  r.openai.api_key_env = TextParam(p, s, "llm_api_key_env");
  r.openai.timeout_s = Param(p, s, "llm_timeout_s");
  r.openai.max_retries = static_cast<int>(Param(p, s, "llm_retries"));
  r.openai.backoff_s = Param(p, s, "llm_backoff_s");
  r.openai.images = Param(p, s, "llm_images") != 0.0;
  r.openai.prompts = TextParam(p, s, "prompts");
  return r;
}

reasoning::Reply AskCounted(reasoning::Reasoner& reasoner, const reasoning::Request& request, ReasoningStats* stats,
                            spdlog::logger& log, const char* who) {
  reasoning::Reply r = reasoner.Ask(request);
  ++stats->calls;
  stats->failures += r.failed;
  stats->fallbacks += r.fallback;
  stats->cache_hits += r.cache_hit;
  stats->tokens += r.prompt_tokens + r.completion_tokens;
  log.debug("{}{} {}: {}{}", who, reasoner.name(), reasoning::QuestionName(request.question), r.reason,
            r.failed ? " (failed: " + r.status + ")" : "");
  return r;
}

}  // namespace zsn::agent
