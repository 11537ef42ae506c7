#include "core/file_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <thread>
#include <vector>

#include "core/error.h"

namespace zsn::api {
namespace {

TEST(FileIo, WritesAtomicallyAndReadsBack) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("zsn_file_io_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/a.txt";
  WriteFileAtomic(path, "one\ntwo\n");
  EXPECT_EQ(ReadFile(path), "one\ntwo\n");
  WriteFileAtomic(path, "three");
  EXPECT_EQ(ReadFile(path), "three");
  // No temporary file is left beside it.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
  EXPECT_THROW(ReadFile(path), IoError);
}

// Threads writing one file at once: each write lands whole (a temporary of its
// own per thread and call), none fails, and no temporary is left behind.
TEST(FileIo, ConcurrentWritesOfOneFileEachLandWhole) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("zsn_file_io_mt_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  const std::string path = dir + "/shared.txt";
  std::vector<std::string> payloads;
  for (int t = 0; t < 6; ++t) payloads.push_back(std::string(200000, static_cast<char>('a' + t)));
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 6; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 20; ++k) {
        try {
          WriteFileAtomic(path, payloads[t]);
        } catch (const IoError&) {
          ++failures;
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
  const std::string got = ReadFile(path);
  EXPECT_NE(std::find(payloads.begin(), payloads.end(), got), payloads.end()) << "a mixed or cut file of " << got.size();
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(FileIo, CsvFieldsAreQuotedOnlyWhenNeeded) {
  EXPECT_EQ(CsvField("plain"), "plain");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
}

}  // namespace
}  // namespace zsn::api
