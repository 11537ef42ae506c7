#include "benchmark/harness/machine_info.h"

#include <dlfcn.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "agent/sbert/bert.h"

namespace zsn::bench {
namespace {

bool SimdFlag(const std::string& f) {
  return f == "sse4_1" || f == "sse4_2" || f == "avx" || f == "avx2" || f == "fma" || f.rfind("avx512", 0) == 0 ||
         f.rfind("amx", 0) == 0;
}

std::string AfterColon(const std::string& line) {
  const size_t colon = line.find(':');
  if (colon == std::string::npos) return "";
  const size_t begin = line.find_first_not_of(" \t", colon + 1);
  return begin == std::string::npos ? "" : line.substr(begin);
}

// OpenBLAS's core when the process has it loaded (through libtorch or OpenCV), looked up at run time so that
// nothing links it for this.
std::string OpenBlasCore() {
  using Fn = char* (*)();
  const auto fn = reinterpret_cast<Fn>(::dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  if (!fn) return "not loaded";
  const char* name = fn();
  return name ? name : "unknown";
}

}  // namespace

nlohmann::json CpuFromCpuinfo(const std::string& cpuinfo) {
  std::istringstream in(cpuinfo);
  std::string model, flags;
  bool have_flags = false;
  for (std::string line; std::getline(in, line);) {
    if (model.empty() && line.rfind("model name", 0) == 0) model = AfterColon(line);
    if (!have_flags && line.rfind("flags", 0) == 0) {
      std::istringstream words(AfterColon(line));
      for (std::string w; words >> w;) {
        if (SimdFlag(w)) flags += (flags.empty() ? "" : " ") + w;
      }
      have_flags = true;
    }
  }
  return {{"model", model.empty() ? "unknown" : model}, {"simd_flags", flags}};
}

nlohmann::json MachineInfo() {
  std::ifstream f("/proc/cpuinfo");
  std::stringstream text;
  text << f.rdbuf();
  nlohmann::json cpu = CpuFromCpuinfo(text.str());
  cpu["cores"] = std::thread::hardware_concurrency();
  nlohmann::json environment = nlohmann::json::object();
  for (const char* name : {"ATEN_CPU_CAPABILITY", "OPENBLAS_CORETYPE", "OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS"}) {
    const char* v = std::getenv(name);
    environment[name] = v ? v : "";
  }
  return {{"cpu", cpu},
          {"dispatch", {{"libtorch", agent::sbert::TorchCpuCapability()}, {"openblas", OpenBlasCore()}}},
          {"environment", environment}};
}

}  // namespace zsn::bench
