// One libFuzzer target: ZSN_FUZZ_TARGET(bytes) { parse(bytes); } defines
// LLVMFuzzerTestOneInput. A parser may refuse its input only with one of the
// project's named errors (zsn::Error and its kinds: FormatError, IoError);
// any other exception escapes and libFuzzer reports it as a crash, as it does
// a sanitizer's finding (ASan: memory, UBSan: undefined behaviour such as a
// cast that overflows).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"

#define ZSN_FUZZ_TARGET(bytes)                                                      \
  static void ZsnFuzzOne(const std::string& bytes);                                 \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {         \
    try {                                                                           \
      ZsnFuzzOne(std::string(reinterpret_cast<const char*>(data), size));           \
    } catch (const zsn::Error&) {                                                   \
    }                                                                               \
    return 0;                                                                       \
  }                                                                                 \
  static void ZsnFuzzOne(const std::string& bytes)
