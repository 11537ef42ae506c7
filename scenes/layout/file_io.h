// File I/O lives in the leaf module (core/file_io.h); the house library
// uses it under its own namespace.
#pragma once

#include "core/file_io.h"

namespace zsn::scenes {

using api::CsvField;
using api::ReadFile;
using api::WriteFileAtomic;

}  // namespace zsn::scenes
