// Habitat-Lab ObjectNav episode sets (JSON), read into zsonbench's episodes.
#include "sim/env/habitat_episodes.h"
#include "tests/fuzz/fuzz_target.h"

ZSN_FUZZ_TARGET(bytes) { zsn::sim::ParseHabitatEpisodes(bytes, "fuzz.json"); }
