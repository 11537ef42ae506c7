#include "benchmark/cli/reasoning_commands.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "agent/reasoning/prompts.h"
#include "agent/reasoning/registry.h"
#include "agent/reasoning/training/count_commonsense.h"
#include "core/error.h"

namespace zsn::cli {
namespace {

namespace rs = agent::reasoning;

struct CountArgs {
  std::string data = "../shared/data";
  std::string out = rs::kCommonsensePath;
};

void CountTables(const CountArgs& a) {
  const rs::CommonsenseTables t = rs::CountCommonsense(a.data);
  std::filesystem::create_directories(std::filesystem::path(a.out).parent_path());
  std::ofstream(a.out) << t.ToJson();
  std::printf("commonsense: %s\n-> %s\n", t.sources.c_str(), a.out.c_str());
  // What it says of the MP3D ObjectNav targets: the two likeliest rooms of each.
  for (api::ObjectCategory k : api::Hm3dTargets()) {
    const std::vector<double> p = t.RoomsGivenObject(k);
    int a1 = 0, a2 = 1;
    for (int r = 0; r < api::kNumRoomTypes; ++r) {
      if (p[r] > p[a1]) a2 = a1, a1 = r;
      else if (r != a1 && p[r] > p[a2]) a2 = r;
    }
    std::printf("  %-12s %s %.2f, %s %.2f\n", std::string(api::ObjectCategoryText(k)).c_str(),
                std::string(api::RoomTypeText(static_cast<api::RoomType>(a1))).c_str(), p[a1],
                std::string(api::RoomTypeText(static_cast<api::RoomType>(a2))).c_str(), p[a2]);
  }
}

struct ReasonArgs {
  std::string target = "toilet";
  std::string backend = "embedded";
  std::string base_url, model, api_key_env, cache;
  double timeout_s = 30.0;
  std::string cache_mode = "replay";
  std::vector<std::string> params;  // NAME=VALUE, any reasoner flag (ReasonerParams)
  bool show_prompt = false;
  // The reasoner flags these give.
  api::Params Flags() const {
    api::Params p = {{"reasoner", backend},       {"llm_base_url", base_url}, {"llm_model", model},
                     {"llm_api_key_env", api_key_env}, {"llm_timeout_s", timeout_s}, {"reasoner_cache", cache},
                     {"reasoner_cache_mode", cache_mode}};
    for (const std::string& kv : params) {
      const size_t eq = kv.find('=');
      if (eq == std::string::npos) throw Error("--param " + kv + ": expected NAME=VALUE");
      p[kv.substr(0, eq)] = api::ParamValue::Parse(kv.substr(eq + 1));
    }
    api::CheckParams(p, rs::ReasonerParams(), "the reasoner");
    return p;
  }
};

// The commonsense question (all room types as candidates) to the chosen reasoner.
void AskRooms(const ReasonArgs& a) {
  const auto target = api::ObjectCategoryFromName(a.target);
  if (!target) throw Error("unknown target category \"" + a.target + "\"");
  rs::Request q;
  q.question = rs::Question::kRooms;
  q.target = *target;
  for (api::RoomType r : api::AllRoomTypes()) {
    rs::Candidate c;
    c.id = static_cast<int>(r);
    c.room = r;
    q.candidates.push_back(c);
  }
  if (a.show_prompt) {
    const rs::PromptSet prompts = rs::PromptSet::Load(api::Resolve(a.Flags(), rs::ReasonerParams()).at("prompts").text());
    std::printf("--- system\n%s--- user\n%s\n---\n", prompts.system.c_str(), rs::RenderPrompt(prompts, q).c_str());
  }
  std::unique_ptr<rs::Reasoner> reasoner = rs::MakeReasoner(a.Flags());
  reasoner->Reset(0);
  const rs::Reply r = reasoner->Ask(q);
  if (r.failed) std::printf("failed: %s%s\n", r.status.c_str(), r.fallback ? " (the embedded reasoner answered)" : "");
  for (const rs::Ranked& x : r.ranked) {
    std::printf("  %-12s %.3f\n", std::string(api::RoomTypeText(static_cast<api::RoomType>(x.id))).c_str(), x.score);
  }
  std::printf("reason: %s\ntokens: %d prompt, %d completion%s\n", r.reason.c_str(), r.prompt_tokens, r.completion_tokens,
              r.cache_hit ? " (from the cache)" : "");
}

}  // namespace

void AddReasoningCommands(CLI::App& app, CLI::App& train) {
  auto ca = std::make_shared<CountArgs>();
  auto* c = train.add_subcommand("commonsense", "count the embedded reasoner's commonsense tables (MP3D train rooms, ProcTHOR)");
  c->add_option("--data", ca->data, "the shared data folder (mp3d-rooms/, procthor/)")->capture_default_str();
  c->add_option("--out", ca->out, "the tables file")->capture_default_str();
  c->callback([ca] { CountTables(*ca); });

  auto ra = std::make_shared<ReasonArgs>();
  auto* r = app.add_subcommand("reason", "ask a reasoner the commonsense question: which rooms hold TARGET");
  r->add_option("--target", ra->target, "the object category")->capture_default_str();
  r->add_option("--reasoner", ra->backend, "a backend: " + rs::Backends().KnownNames())->capture_default_str();
  r->add_option("--base-url", ra->base_url, "openai: the endpoint, up to /chat/completions");
  r->add_option("--model", ra->model, "openai: the model");
  r->add_option("--api-key-env", ra->api_key_env, "openai: the NAME of the variable holding the key");
  r->add_option("--timeout", ra->timeout_s, "openai: seconds per attempt")->capture_default_str();
  r->add_option("--cache", ra->cache, "a response cache file");
  r->add_option("--cache-mode", ra->cache_mode, "record, replay, replay-only")->capture_default_str();
  r->add_option("--param", ra->params, "NAME=VALUE for any other reasoner flag (repeatable; zsonbench policies lists them)");
  r->add_flag("--show-prompt", ra->show_prompt, "print the prompt first");
  r->callback([ra] { AskRooms(*ra); });
}

}  // namespace zsn::cli
