// The safetensors format (Hugging Face): an 8-byte little-endian header
// length, a JSON header {name: {"dtype", "shape", "data_offsets": [begin,
// end]}, "__metadata__": {...}}, then the raw little-endian tensor bytes.
// Reads F32, F16 and BF16 tensors (as float) and writes F32. Plain C++: the
// torch side converts.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace zsn::agent::sbert {

struct HostTensor {
  std::vector<int64_t> shape;
  std::vector<float> data;  // row-major
  int64_t numel() const;
};

using TensorMap = std::map<std::string, HostTensor>;

// Errors (a short file, a header that is not JSON, offsets outside the data,
// an unsupported dtype, a shape that does not match its bytes) name the file
// and the tensor.
TensorMap ReadSafetensors(const std::string& path);
// The same from a file's bytes (`path` names it in errors).
TensorMap ParseSafetensors(const std::string& bytes, const std::string& path);
// Written atomically, tensors in name order, with the metadata strings given.
void WriteSafetensors(const std::string& path, const TensorMap& tensors,
                      const std::map<std::string, std::string>& metadata = {});

}  // namespace zsn::agent::sbert
