// The layout JSON (docs/layout-format.md).
#include "scenes/layout/layout_json.h"
#include "tests/fuzz/fuzz_target.h"

ZSN_FUZZ_TARGET(bytes) { zsn::scenes::ParseLayout(bytes, "fuzz.layout.json"); }
