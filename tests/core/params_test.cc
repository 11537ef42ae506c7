#include "core/params.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace zsn::api {
namespace {

struct Inner {
  int depth = 3;
};
struct Config {
  double scale = 1.5;
  int count = 4;
  bool on = true;
  std::string path = "models/x";
  Inner inner;
};

ParamTable<Config> Table() {
  ParamTable<Config> t;
  t.Add("scale", &Config::scale, "a number")
      .Add("count", &Config::count, "an int")
      .Add("on", &Config::on, "a switch")
      .Add("path", &Config::path, "a text")
      .Field("depth", [](Config& c) -> int& { return c.inner.depth; }, "a nested field");
  return t;
}

// One declaration gives the specs (the struct's defaults, in order) and fills the struct.
TEST(ParamTable, TheSpecsAreTheStructsDefaultsAndBindFillsIt) {
  const std::vector<ParamSpec> specs = Table().Specs();
  ASSERT_EQ(specs.size(), 5u);
  EXPECT_EQ(specs[0].name, "scale");
  EXPECT_EQ(specs[0].default_value.number(), 1.5);
  EXPECT_EQ(specs[2].default_value.number(), 1.0);  // a bool is 0 or 1
  EXPECT_EQ(specs[3].default_value.text(), "models/x");
  EXPECT_EQ(specs[4].name, "depth");
  EXPECT_EQ(specs[4].default_value.number(), 3.0);
  const Config c = Table().Bind({{"count", 7.9}, {"on", 0}, {"path", "elsewhere"}, {"depth", 5}, {"unrelated", 1}});
  EXPECT_EQ(c.scale, 1.5);  // not given: the default
  EXPECT_EQ(c.count, 7);    // an int truncates, as the flags always did
  EXPECT_FALSE(c.on);
  EXPECT_EQ(c.path, "elsewhere");
  EXPECT_EQ(c.inner.depth, 5);
  Config other;
  other.scale = 9.0;
  EXPECT_EQ(Table().Specs(other)[0].default_value.number(), 9.0);  // a part's own defaults (eam-mhr's)
}

TEST(Params, UnknownNamesAndKindsAreErrorsNamingThePart) {
  const std::vector<ParamSpec> specs = Table().Specs();
  EXPECT_NO_THROW(CheckParams({{"scale", 2}, {"path", "p"}}, specs, "policy 'x'"));
  try {
    CheckParams({{"warp", 2}}, specs, "policy 'x'");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "policy 'x' has no parameter 'warp'");
  }
  EXPECT_THROW(CheckParams({{"path", 3}}, specs, "policy 'x'"), Error);
  EXPECT_THROW(CheckParams({{"scale", "big"}}, specs, "policy 'x'"), Error);
  const Params all = Resolve({{"count", 2}}, specs);
  EXPECT_EQ(all.size(), specs.size());
  EXPECT_EQ(all.at("count").number(), 2.0);
  EXPECT_EQ(all.at("path").text(), "models/x");
}

// Two parts may share a flag only with one default.
TEST(Params, MergedSpecsKeepOneOfEachAndRefuseTwoDefaults) {
  const std::vector<ParamSpec> a = {{"tables", "t.json", "the tables"}, {"x", 1, "x"}};
  const std::vector<ParamSpec> merged = MergeSpecs(a, {{"tables", "t.json", "the same"}, {"y", 2, "y"}}, "part b");
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[0].help, "the tables");  // the first declaration's
  EXPECT_EQ(merged[2].name, "y");
  try {
    MergeSpecs(a, {{"tables", "other.json", "t"}}, "the reasoner backend b");
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'tables'"), std::string::npos) << m;
    EXPECT_NE(m.find("by the reasoner backend b"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace zsn::api
