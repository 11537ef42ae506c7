// A reasoner's reply (an MLLM's chat completion text), read strictly against
// a frontier question with candidates 0 to 4.
#include "agent/reasoning/prompts.h"
#include "tests/fuzz/fuzz_target.h"

ZSN_FUZZ_TARGET(bytes) {
  zsn::agent::reasoning::Request request;
  request.question = zsn::agent::reasoning::Question::kFrontiers;
  for (int i = 0; i < 5; ++i) {
    zsn::agent::reasoning::Candidate c;
    c.id = i;
    request.candidates.push_back(c);
  }
  std::string error;
  zsn::agent::reasoning::ParseReply(bytes, request, &error);
}
