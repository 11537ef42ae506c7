// R2V vector plans (text): parsed and imported (rooms, walls, doors fitted).
#include "scenes/r2v/r2v_importer.h"
#include "tests/fuzz/fuzz_target.h"

ZSN_FUZZ_TARGET(bytes) { zsn::scenes::ImportR2v(bytes, "fuzz", "fuzz.txt"); }
