#include "scenarios/cli.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace swarm3d::scenarios {
namespace {

/// argv-style storage for ArgReader.
struct Argv {
  explicit Argv(std::vector<std::string> args) : strings(std::move(args)) {
    for (auto& s : strings) pointers.push_back(s.data());
  }
  int argc() const { return static_cast<int>(pointers.size()); }
  char** argv() { return pointers.data(); }
  std::vector<std::string> strings;
  std::vector<char*> pointers;
};

TEST(ArgReader, ReadsFlagsValuesAndPositionalsInOrder) {
  Argv a({"file.yaml", "--out", "dir", "--seed=7", "--quiet"});
  ArgReader args(a.argc(), a.argv());
  EXPECT_EQ(args.Positional(), "file.yaml");
  std::string value;
  EXPECT_FALSE(args.Value("--seed", value));
  EXPECT_TRUE(args.Value("--out", value));
  EXPECT_EQ(value, "dir");
  EXPECT_TRUE(args.Value("--seed", value));
  EXPECT_EQ(value, "7");
  EXPECT_FALSE(args.Flag("--frames"));
  EXPECT_TRUE(args.Flag("--quiet"));
  EXPECT_TRUE(args.Done());
}

TEST(ArgReader, MissingValueAndUnknownOptionAreUsageErrors) {
  Argv missing({"--out"});
  ArgReader a(missing.argc(), missing.argv());
  std::string value;
  EXPECT_THROW(a.Value("--out", value), UsageError);

  Argv unknown({"--bogus"});
  ArgReader b(unknown.argc(), unknown.argv());
  EXPECT_THROW(b.Positional(), UsageError);
}

TEST(ParseSet, SplitsAtTheFirstEquals) {
  const SetOverride s = ParseSet("algorithm.weights=[1, 2=3]");
  EXPECT_EQ(s.key, "algorithm.weights");
  EXPECT_EQ(s.value, "[1, 2=3]");
  EXPECT_EQ(ParseSet("name=").value, "");
}

TEST(ParseSet, RejectsMissingEqualsAndMalformedKeys) {
  EXPECT_THROW(ParseSet("comms.range"), UsageError);
  EXPECT_THROW(ParseSet("=3"), UsageError);
  EXPECT_THROW(ParseSet("comms..range=3"), UsageError);
  EXPECT_THROW(ParseSet("comms.range.=3"), UsageError);
  EXPECT_THROW(ParseSet("comms range=3"), UsageError);
  try {
    ParseSet("comms.range");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--set comms.range: expected key.path=value");
  }
}

TEST(ParseNumbers, AcceptWholeTextOnly) {
  EXPECT_EQ(ParseUint("42", "--seed"), 42u);
  EXPECT_THROW(ParseUint("-1", "--seed"), UsageError);
  EXPECT_THROW(ParseUint("4x", "--seed"), UsageError);
  EXPECT_THROW(ParseUint("", "--seed"), UsageError);
  EXPECT_DOUBLE_EQ(ParseNumber("-2.5e1", "x"), -25.0);
  EXPECT_THROW(ParseNumber("inf", "x"), UsageError);
  EXPECT_THROW(ParseNumber("1.5.2", "x"), UsageError);
  try {
    ParseUint("abc", "--seed");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--seed: expected a whole number >= 0 (got abc)");
  }
}

TEST(ParseNumbers, TrialsAreBoundedSoNoCountOverflowsMemory) {
  EXPECT_EQ(ParseTrials("1"), 1u);
  EXPECT_EQ(ParseTrials("1000000"), kMaxTrials);
  EXPECT_THROW(ParseTrials("0"), UsageError);
  EXPECT_THROW(ParseTrials("1000001"), UsageError);
  EXPECT_THROW(ParseTrials("9223372036854775808"), UsageError);
  EXPECT_THROW(ParseTrials("18446744073709551616"), UsageError);
}

TEST(ParseSize, ReadsWidthByHeightWithinBounds) {
  int w = 0, h = 0;
  ParseSize("640x480", w, h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  EXPECT_THROW(ParseSize("640", w, h), UsageError);
  EXPECT_THROW(ParseSize("8x480", w, h), UsageError);
  EXPECT_THROW(ParseSize("640x", w, h), UsageError);
  EXPECT_THROW(ParseSize("640x99999", w, h), UsageError);
}

TEST(ParseFormat, KnowsTableAndJson) {
  EXPECT_EQ(ParseFormat("table"), Format::kTable);
  EXPECT_EQ(ParseFormat("json"), Format::kJson);
  EXPECT_THROW(ParseFormat("xml"), UsageError);
}

}  // namespace
}  // namespace swarm3d::scenarios
