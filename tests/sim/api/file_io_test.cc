#include "sim/api/file_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "sim/api/error.h"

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

TEST(FileIo, CsvFieldsAreQuotedOnlyWhenNeeded) {
  EXPECT_EQ(CsvField("plain"), "plain");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
}

}  // namespace
}  // namespace zsn::api
