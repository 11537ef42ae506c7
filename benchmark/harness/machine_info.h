// What a run's numbers were computed on, for run.json: the CPU (model, cores,
// the SIMD flags that select kernels), the dispatch level of each numeric
// library in this process (libtorch's CPU capability, OpenBLAS's core), and the
// environment variables that change those levels. Rows do not depend on
// libtorch's level (a test forces each level the CPU has and compares rows);
// OpenBLAS's core is recorded, not forced by any test. All of it is there so
// that a difference between machines can be traced.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace zsn::bench {

// Parses /proc/cpuinfo text: the first "model name" and the SIMD flags of the
// first "flags" line (sse4_1, sse4_2, avx, avx2, fma, avx512*, amx*, in the
// file's order).
nlohmann::json CpuFromCpuinfo(const std::string& cpuinfo);

// {"cpu": {...}, "dispatch": {"libtorch": ..., "openblas": ...}, "environment": {...}}
nlohmann::json MachineInfo();

}  // namespace zsn::bench
