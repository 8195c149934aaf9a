// End-to-end tests of `swarm3d run` and `swarm3d algorithms`: the built binary for exit statuses
// and what lands on disk, CmdRun in-process for a full run's outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/commands.h"

namespace swarm3d::scenarios {
namespace {

namespace fs = std::filesystem;

std::string ReadAll(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh working folder per test, removed at the end.
class CmdRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("swarm3d_cmd_run_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs the swarm3d binary in dir_ with args; returns its exit status, stderr in err.
  int Swarm3d(const std::string& args, std::string& err) {
    const std::string command = "cd '" + dir_.string() + "' && '" SWARM3D_BINARY "' " + args +
                                " >stdout.txt 2>stderr.txt";
    const int status = std::system(command.c_str());
    err = ReadAll(dir_ / "stderr.txt");
    fs::remove(dir_ / "stdout.txt");
    fs::remove(dir_ / "stderr.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  void Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }

  /// Entries of dir_ (after Swarm3d cleaned up its capture files).
  int Entries() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++n;
    return n;
  }

  fs::path dir_;
};

TEST_F(CmdRunTest, BadScenarioExitsTwoWithOneLineAndWritesNothing) {
  Write("bad.yaml", "name: bad\ncomms:\n  range: -3\n");
  std::string err;
  EXPECT_EQ(Swarm3d("run bad.yaml", err), 2);
  EXPECT_EQ(err, "bad.yaml:3: comms.range: must be > 0 (got -3)\n");
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  EXPECT_EQ(Entries(), 1);  // only bad.yaml
}

TEST_F(CmdRunTest, BadSetAndBadUsageExitTwo) {
  Write("ok.yaml", "name: ok\n");
  std::string err;
  EXPECT_EQ(Swarm3d("run ok.yaml --set comms.rnage=3", err), 2);
  EXPECT_EQ(err, "ok.yaml:<--set>: comms.rnage: unknown key (did you mean 'range'?)\n");
  EXPECT_EQ(Swarm3d("run ok.yaml --seed minus", err), 2);
  EXPECT_EQ(err, "swarm3d run: --seed: expected a whole number >= 0 (got minus)\n");
  EXPECT_EQ(Swarm3d("run", err), 2);
  EXPECT_EQ(Swarm3d("run missing.yaml", err), 2);
  EXPECT_EQ(err, "missing.yaml: cannot open the file\n");
  EXPECT_EQ(Swarm3d("frobnicate", err), 2);
  EXPECT_EQ(Entries(), 1);  // only ok.yaml
}

TEST_F(CmdRunTest, UnwritableOutputFolderExitsOneBeforeRunning) {
  Write("ok.yaml", "name: ok\nvehicles: {count: 2}\n");
  Write("blocker", "a file where the folder should be\n");
  std::string err;
  EXPECT_EQ(Swarm3d("run ok.yaml --quiet --out blocker/out", err), 1);
  EXPECT_NE(err.find("blocker/out"), std::string::npos) << err;
  EXPECT_EQ(Entries(), 2);
}

TEST_F(CmdRunTest, HelpIsShortAndExitsZero) {
  std::string err;
  EXPECT_EQ(Swarm3d("--help", err), 0);
  EXPECT_EQ(Swarm3d("run --help", err), 0);
  EXPECT_EQ(Swarm3d("algorithms --format json", err), 0);
  EXPECT_EQ(Swarm3d("algorithms --format xml", err), 2);
}

TEST_F(CmdRunTest, InProcessRunWritesMetricsAndSummary) {
  const char* root = std::getenv("SWARM3D_SOURCE_DIR");
  ASSERT_NE(root, nullptr);
  const std::string file = std::string(root) + "/scenarios/rendezvous.yaml";
  const std::string out = (dir_ / "run").string();
  std::vector<std::string> args = {file, "--out", out, "--quiet", "--seed", "3",
                                   "--set", "stop.max_rounds=5"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  ASSERT_EQ(CmdRun(static_cast<int>(argv.size()), argv.data()), 0);

  const std::string csv = ReadAll(dir_ / "run" / "metrics.csv");
  EXPECT_EQ(csv.rfind("round,time_s,live,path_length_m,collisions,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);  // header + 5 rounds
  const std::string json = ReadAll(dir_ / "run" / "summary.json");
  for (const char* key : {"\"scenario\": \"rendezvous\"", "\"seed\": 3", "\"trial\": 0",
                          "\"version\":", "\"success\": false", "\"rounds\": 5",
                          "\"sim_time_s\": 2.5", "\"wall_time_s\":", "\"path_length_m\":",
                          "\"collisions\":", "\"stop_reason\": \"max_rounds\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << " in\n" << json;
  }
  // only the two outputs: no temp files, no frames
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_ / "run")) ++entries;
  EXPECT_EQ(entries, 2);
}

}  // namespace
}  // namespace swarm3d::scenarios
