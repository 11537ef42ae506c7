// Included once by each sbert test: one libtorch thread, since tests run beside
// each other (ctest -j) and OpenMP threads waiting for busy cores slow
// everything down.
#pragma once

#include "agent/sbert/bert.h"

namespace zsn::agent::sbert::testing {

[[maybe_unused]] inline const bool kOneThread = [] {
  SetTorchThreads(1);
  return true;
}();

}  // namespace zsn::agent::sbert::testing
