// Suite files (TOML, docs/harness.md).
#include "benchmark/harness/suite.h"
#include "tests/fuzz/fuzz_target.h"

ZSN_FUZZ_TARGET(bytes) { zsn::bench::ParseSuite(bytes, "fuzz.toml"); }
