// RPLAN plans (JSON): parsed and imported.
#include "scenes/rplan/rplan_importer.h"
#include "tests/fuzz/fuzz_target.h"

ZSN_FUZZ_TARGET(bytes) { zsn::scenes::ImportRplan(bytes, "fuzz", "fuzz.json"); }
