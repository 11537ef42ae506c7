// The prompts a language-model backend sends, and the strict reading of its
// replies. The templates are text files in agent/reasoning/prompts/ (one per
// Question, plus system.txt; docs/reasoning.md shows them), with fields
// {{target}}, {{candidates}}, {{likely_rooms}}, {{robot_room}}, {{objects}}.
// Rendering is deterministic (fixed number formats), so a prompt's text can key
// a response cache.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "agent/reasoning/reasoner.h"

namespace zsn::agent::reasoning {

inline constexpr const char* kPromptsDir = "agent/reasoning/prompts";

struct PromptSet {
  std::string system;
  std::map<Question, std::string> templates;
  // Reads DIR/system.txt and DIR/<question>.txt; a missing file or an unknown
  // {{field}} is an error naming the file.
  static PromptSet Load(const std::string& dir);
};

// The user message of a request.
std::string RenderPrompt(const PromptSet& prompts, const Request& request);

// A reply's text read strictly: one JSON object (a ```json fence around it is
// allowed), "ranked" a non-empty list of {"id": a candidate id, "score": a
// number in [0, 1]} without repeated ids, "reason" a string if present.
// nullopt with `error` set otherwise.
std::optional<Reply> ParseReply(const std::string& content, const Request& request, std::string* error);

}  // namespace zsn::agent::reasoning
