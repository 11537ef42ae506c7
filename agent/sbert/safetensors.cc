#include "agent/sbert/safetensors.h"

#include <cstring>

#include <nlohmann/json.hpp>

#include "core/file_io.h"
#include "core/error.h"

namespace zsn::agent::sbert {
namespace {

float HalfToFloat(uint16_t h) {
  const uint32_t sign = (h & 0x8000u) << 16;
  uint32_t exp = (h >> 10) & 0x1F, man = h & 0x3FF, bits;
  if (exp == 0) {
    if (man == 0) {
      bits = sign;
    } else {  // subnormal: normalise
      exp = 127 - 15 + 1;
      while (!(man & 0x400)) {
        man <<= 1;
        --exp;
      }
      bits = sign | (exp << 23) | ((man & 0x3FF) << 13);
    }
  } else if (exp == 0x1F) {
    bits = sign | 0x7F800000u | (man << 13);
  } else {
    bits = sign | ((exp + 127 - 15) << 23) | (man << 13);
  }
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

float Bf16ToFloat(uint16_t b) {
  const uint32_t bits = static_cast<uint32_t>(b) << 16;
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

}  // namespace

int64_t HostTensor::numel() const {
  int64_t n = 1;
  for (int64_t d : shape) n *= d;
  return n;
}

TensorMap ReadSafetensors(const std::string& path) { return ParseSafetensors(api::ReadFile(path), path); }

TensorMap ParseSafetensors(const std::string& bytes, const std::string& path) {
  if (bytes.size() < 8) throw FormatError(path + ": too short for a safetensors file");
  uint64_t header_len = 0;
  for (int i = 7; i >= 0; --i) header_len = (header_len << 8) | static_cast<unsigned char>(bytes[i]);
  if (header_len > bytes.size() - 8) throw FormatError(path + ": the header length runs past the end of the file");
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(bytes.substr(8, header_len));
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(path + ": the header is not JSON: " + e.what());
  }
  if (!header.is_object()) throw FormatError(path + ": the header is not a JSON object");
  const size_t base = 8 + header_len;
  const size_t data_size = bytes.size() - base;
  TensorMap out;
  for (const auto& [name, info] : header.items()) {
    if (name == "__metadata__") continue;
    const std::string where = path + ": tensor '" + name + "'";
    try {
      const std::string dtype = info.at("dtype").get<std::string>();
      HostTensor t;
      t.shape = info.at("shape").get<std::vector<int64_t>>();
      const auto offsets = info.at("data_offsets").get<std::vector<uint64_t>>();
      if (offsets.size() != 2 || offsets[0] > offsets[1] || offsets[1] > data_size) {
        throw FormatError(where + ": data_offsets outside the data");
      }
      // The element count, checked against overflow: no tensor holds more
      // values than the file has bytes (each value is 2 or 4 of them).
      uint64_t count = 1;
      for (int64_t d : t.shape) {
        if (d < 0) throw FormatError(where + ": a negative dimension");
        if (d != 0 && count > data_size / static_cast<uint64_t>(d)) {
          throw FormatError(where + ": its shape holds more values than the file has bytes");
        }
        count *= static_cast<uint64_t>(d);
      }
      const size_t width = dtype == "F32" ? 4 : (dtype == "F16" || dtype == "BF16") ? 2 : 0;
      if (width == 0) throw FormatError(where + ": dtype " + dtype + " is not supported (F32, F16, BF16)");
      const uint64_t n = static_cast<uint64_t>(t.numel());
      if (offsets[1] - offsets[0] != n * width) {
        throw FormatError(where + ": " + std::to_string(offsets[1] - offsets[0]) + " bytes for " + std::to_string(n) +
                          " values of " + dtype);
      }
      t.data.resize(n);
      const char* p = bytes.data() + base + offsets[0];
      for (uint64_t i = 0; i < n; ++i) {
        if (width == 4) {
          uint32_t v = 0;
          for (int k = 3; k >= 0; --k) v = (v << 8) | static_cast<unsigned char>(p[4 * i + k]);
          std::memcpy(&t.data[i], &v, 4);
        } else {
          const uint16_t v = static_cast<uint16_t>(static_cast<unsigned char>(p[2 * i]) |
                                                   (static_cast<unsigned char>(p[2 * i + 1]) << 8));
          t.data[i] = dtype == "F16" ? HalfToFloat(v) : Bf16ToFloat(v);
        }
      }
      out.emplace(name, std::move(t));
    } catch (const nlohmann::json::exception& e) {
      throw FormatError(where + ": " + e.what());
    }
  }
  return out;
}

void WriteSafetensors(const std::string& path, const TensorMap& tensors, const std::map<std::string, std::string>& metadata) {
  nlohmann::json header = nlohmann::json::object();
  if (!metadata.empty()) header["__metadata__"] = metadata;
  uint64_t offset = 0;
  for (const auto& [name, t] : tensors) {
    if (static_cast<int64_t>(t.data.size()) != t.numel()) {
      throw Error("WriteSafetensors: tensor '" + name + "' has " + std::to_string(t.data.size()) +
                  " values for its shape");
    }
    const uint64_t size = 4 * t.data.size();
    header[name] = {{"dtype", "F32"}, {"shape", t.shape}, {"data_offsets", {offset, offset + size}}};
    offset += size;
  }
  std::string text = header.dump();
  while ((8 + text.size()) % 8 != 0) text += ' ';  // the data starts aligned, as the reference writer does
  std::string out(8, '\0');
  uint64_t len = text.size();
  for (int i = 0; i < 8; ++i) out[i] = static_cast<char>((len >> (8 * i)) & 0xFF);
  out += text;
  out.reserve(out.size() + offset);
  for (const auto& [name, t] : tensors) {
    for (float f : t.data) {
      uint32_t v;
      std::memcpy(&v, &f, 4);
      for (int k = 0; k < 4; ++k) out += static_cast<char>((v >> (8 * k)) & 0xFF);
    }
  }
  api::WriteFileAtomic(path, out);
}

}  // namespace zsn::agent::sbert
