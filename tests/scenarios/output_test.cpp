#include "scenarios/output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "tests/scenarios/test_dir.h"

namespace swarm3d::scenarios {
namespace {

namespace fs = std::filesystem;

using test_support::ReadAll;

/// A fresh folder under the system temp dir, removed at the end of the test.
struct TempDir {
  TempDir() : path(test_support::FreshTestDir("swarm3d_output_test_")) {}
  ~TempDir() { fs::remove_all(path); }
  fs::path path;
};

TEST(FormatNumber, ShortestRoundTrip) {
  EXPECT_EQ(FormatNumber(3.0), "3");
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(-2.5), "-2.5");
  EXPECT_EQ(FormatNumber(1e-7), "1e-07");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(FormatNumber(third)), third);
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(Json, QuotesAndEscapes) {
  EXPECT_EQ(JsonQuote("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
}

TEST(Json, SummaryHasEveryEntryInOrderWithItsType) {
  const controllers::Summary summary = {
      {"scenario", std::string("rendezvous")},
      {"seed", int64_t{7}},
      {"success", true},
      {"sim_time_s", 12.5},
      {"errors", std::vector<double>{1.0, 0.25}},
      {"bad", std::numeric_limits<double>::infinity()},
  };
  EXPECT_EQ(SummaryJson(summary),
            "{\n"
            "  \"scenario\": \"rendezvous\",\n"
            "  \"seed\": 7,\n"
            "  \"success\": true,\n"
            "  \"sim_time_s\": 12.5,\n"
            "  \"errors\": [1, 0.25],\n"
            "  \"bad\": null\n"
            "}\n");
}

TEST(Json, NestsArraysAndObjects) {
  JsonWriter json;
  json.BeginArray();
  json.BeginObject();
  json.Key("name");
  json.Value("a");
  json.Key("params");
  json.BeginArray();
  json.EndArray();
  json.EndObject();
  json.Value(int64_t{2});
  json.EndArray();
  EXPECT_EQ(json.str(),
            "[\n"
            "  {\n"
            "    \"name\": \"a\",\n"
            "    \"params\": []\n"
            "  },\n"
            "  2\n"
            "]\n");
}

TEST(Csv, HeaderThenOneLinePerRow) {
  EXPECT_EQ(MetricsCsv({"round", "time_s", "spread_m"}, {{1, 0.5, 12.25}, {2, 1, 3}}),
            "round,time_s,spread_m\n1,0.5,12.25\n2,1,3\n");
  EXPECT_EQ(MetricsCsv({"a,b"}, {}), "\"a,b\"\n");
}

TEST(WriteFileAtomic, WritesReplacesAndLeavesNoTempFile) {
  TempDir dir;
  const fs::path file = dir.path / "summary.json";
  WriteFileAtomic(file, "first\n");
  WriteFileAtomic(file, "second\n");
  EXPECT_EQ(ReadAll(file), "second\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path)) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(WriteFileAtomic, FailureNamesThePathAndLeavesNothing) {
  TempDir dir;
  const fs::path file = dir.path / "missing_folder" / "metrics.csv";
  try {
    WriteFileAtomic(file, "x");
    FAIL() << "expected a write error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir.path / "missing_folder"));
}

TEST(EnsureWritableDir, CreatesNestedFoldersAndRejectsAFile) {
  TempDir dir;
  EnsureWritableDir(dir.path / "a" / "b");
  EXPECT_TRUE(fs::is_directory(dir.path / "a" / "b"));
  EXPECT_TRUE(fs::is_empty(dir.path / "a" / "b"));
  std::ofstream(dir.path / "file") << "x";
  EXPECT_THROW(EnsureWritableDir(dir.path / "file"), std::runtime_error);
  EXPECT_THROW(EnsureWritableDir(dir.path / "file" / "sub"), std::runtime_error);
}

}  // namespace
}  // namespace swarm3d::scenarios
