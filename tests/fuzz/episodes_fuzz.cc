// Episode files: gzipped JSON lines.
#include "sim/env/episode.h"
#include "tests/fuzz/fuzz_target.h"

// A small cap, so a gzip bomb is found in a short run.
ZSN_FUZZ_TARGET(bytes) { zsn::sim::ParseEpisodes(bytes, "fuzz.jsonl.gz", size_t{16} << 20); }
