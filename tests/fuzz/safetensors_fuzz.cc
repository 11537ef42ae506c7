// safetensors files (model weights): header and tensor bytes.
#include "agent/sbert/safetensors.h"
#include "tests/fuzz/fuzz_target.h"

ZSN_FUZZ_TARGET(bytes) { zsn::agent::sbert::ParseSafetensors(bytes, "fuzz.safetensors"); }
