#include "agent/sbert/safetensors.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "scenes/layout/file_io.h"
#include "core/error.h"

namespace zsn::agent::sbert {
namespace {

namespace fs = std::filesystem;

std::string Tmp(const std::string& name) { return (fs::temp_directory_path() / ("zsn_st_" + name)).string(); }

// A file written byte by byte: header length, JSON header, data.
void WriteRaw(const std::string& path, const std::string& header, const std::string& data) {
  std::string out(8, '\0');
  for (int i = 0; i < 8; ++i) out[i] = static_cast<char>((header.size() >> (8 * i)) & 0xFF);
  scenes::WriteFileAtomic(path, out + header + data);
}

TEST(Safetensors, RoundTripsF32) {
  TensorMap t;
  t["b"] = {{2, 3}, {1, 2, 3, 4, 5, -6.5f}};
  t["a.weight"] = {{1}, {0.25f}};
  const std::string path = Tmp("rt.safetensors");
  WriteSafetensors(path, t, {{"format", "pt"}});
  // The data starts on an 8-byte boundary, as the reference writer lays it out.
  const std::string bytes = scenes::ReadFile(path);
  uint64_t n = 0;
  for (int i = 7; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(bytes[i]);
  EXPECT_EQ((8 + n) % 8, 0u);
  EXPECT_EQ(bytes.size(), 8 + n + 4 * 7);
  const TensorMap back = ReadSafetensors(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.at("b").shape, (std::vector<int64_t>{2, 3}));
  EXPECT_EQ(back.at("b").data, t["b"].data);
  EXPECT_EQ(back.at("a.weight").data, t["a.weight"].data);
  fs::remove(path);
}

TEST(Safetensors, ReadsHalfAndBfloat16) {
  // F16 1.0 = 0x3C00, -2.0 = 0xC000, 0.5 = 0x3800; BF16 1.0 = 0x3F80, -3.0 = 0xC040.
  const std::string path = Tmp("half.safetensors");
  const std::string header =
      R"({"h":{"dtype":"F16","shape":[3],"data_offsets":[0,6]},"g":{"dtype":"BF16","shape":[2],"data_offsets":[6,10]}})";
  const std::string data = std::string("\x00\x3C\x00\xC0\x00\x38", 6) + std::string("\x80\x3F\x40\xC0", 4);
  WriteRaw(path, header, data);
  const TensorMap t = ReadSafetensors(path);
  EXPECT_EQ(t.at("h").data, (std::vector<float>{1.0f, -2.0f, 0.5f}));
  EXPECT_EQ(t.at("g").data, (std::vector<float>{1.0f, -3.0f}));
  fs::remove(path);
}

TEST(Safetensors, BadFilesAreErrorsNamingTheTensor) {
  const std::string path = Tmp("bad.safetensors");
  auto message = [&](const std::string& header, const std::string& data) {
    WriteRaw(path, header, data);
    try {
      ReadSafetensors(path);
    } catch (const FormatError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0,4]}})", std::string(4, '\0')).find("'w'"),
            std::string::npos);  // 4 bytes for 2 floats
  EXPECT_NE(message(R"({"w":{"dtype":"F32","shape":[1],"data_offsets":[0,8]}})", std::string(4, '\0'))
                .find("outside the data"), std::string::npos);
  EXPECT_NE(message(R"({"w":{"dtype":"I64","shape":[1],"data_offsets":[0,8]}})", std::string(8, '\0')).find("I64"),
            std::string::npos);
  EXPECT_NE(message("not json", "").find("not JSON"), std::string::npos);
  scenes::WriteFileAtomic(path, "abc");
  EXPECT_THROW(ReadSafetensors(path), FormatError);
  fs::remove(path);
}

// Fuzzing's find: a shape whose element count overflows 64 bits passed the
// size check (the product wrapped) and then read far past the data.
TEST(Safetensors, AShapeThatOverflowsIsAnError) {
  const std::string header = R"({"w":{"dtype":"F32","shape":[4294967296,4294967296],"data_offsets":[0,0]}})";
  std::string bytes(8, '\0');
  bytes[0] = static_cast<char>(header.size());
  try {
    ParseSafetensors(bytes + header, "big.safetensors");
    FAIL();
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("more values than the file has bytes"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace zsn::agent::sbert
