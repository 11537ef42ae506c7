// Data set recipes (TOML, docs/datasets.md).
#include "scenes/dataset/recipe.h"
#include "tests/fuzz/fuzz_target.h"

ZSN_FUZZ_TARGET(bytes) { zsn::scenes::ParseRecipe(bytes, "fuzz.toml"); }
