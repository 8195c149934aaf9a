// batch --resume: an interrupted or killed batch continues from the trials it has, and its
// folder ends byte-identical to an uninterrupted batch's (scenarios/batch_resume.cpp).
#include "scenarios/batch_resume.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scenarios/output.h"
#include "tests/scenarios/test_dir.h"

namespace swarm3d::scenarios {
namespace {

namespace fs = std::filesystem;

using test_support::ReadAll;

class BatchResumeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::FreshTestDir("swarm3d_batch_resume_");
    fs::create_directories(dir_ / "out");
    const char* root = std::getenv("SWARM3D_SOURCE_DIR");
    ASSERT_NE(root, nullptr) << "SWARM3D_SOURCE_DIR is not set (run via ctest)";
    spec_.path = std::string(root) + "/scenarios/formation_tetrahedron_4.yaml";
    spec_.sets = {"stop.max_seconds=20"};
    spec_.variants = ExpandVariants({"algorithm.c0=10,12"});
    spec_.trials = 4;
    spec_.jobs = 2;
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// What cmd_batch writes, into dir_/out.
  void WriteFolder(const BatchResult& result, const std::string& hash) {
    std::ofstream(dir_ / "out" / "trials.csv") << TrialsCsv(result);
    std::ofstream(dir_ / "out" / "batch.json") << BatchManifestJson(ManifestOf(spec_, hash, result));
  }

  fs::path dir_;
  BatchSpec spec_;
};

TEST_F(BatchResumeTest, AnInterruptedBatchResumesToTheSameResults) {
  const BatchResult whole = RunBatch(spec_);
  ASSERT_TRUE(whole.Complete());

  // interrupted once three trials are done, on one worker
  std::atomic<bool> stop{false};
  std::atomic<int> runs{0};
  BatchSpec interrupted = spec_;
  interrupted.jobs = 1;
  interrupted.interrupt = &stop;
  interrupted.run = [&](const Scenario& s) {
    RunResult r = RunScenario(s);
    if (++runs == 3) stop.store(true);
    return r;
  };
  const BatchResult partial = RunBatch(interrupted);
  EXPECT_EQ(partial.DoneCount(), 3u);
  EXPECT_FALSE(partial.Complete());
  const std::string hash = ScenarioFileHash(spec_.path);
  WriteFolder(partial, hash);
  EXPECT_NE(ReadAll(dir_ / "out" / "batch.json").find("\"complete\": false"), std::string::npos);

  const ResumeState state = ReadResumableBatch(dir_ / "out", spec_, hash);
  ASSERT_EQ(state.done.size(), 3u);
  BatchSpec resumed = spec_;
  resumed.prior = state.done;
  std::atomic<int> reruns{0};
  resumed.run = [&](const Scenario& s) {
    ++reruns;
    return RunScenario(s);
  };
  const BatchResult rest = RunBatch(resumed);
  EXPECT_EQ(reruns.load(), 5);  // only the missing trials ran
  ASSERT_TRUE(rest.Complete());
  EXPECT_EQ(TrialsCsv(rest), TrialsCsv(whole));
  EXPECT_EQ(BatchSummaryJson(rest, SummarizeBatch(rest)),
            BatchSummaryJson(whole, SummarizeBatch(whole)));
}

TEST_F(BatchResumeTest, RefusesAFolderOfAnotherBatch) {
  BatchSpec two = spec_;
  two.trials = 1;
  const BatchResult result = RunBatch(two);
  const std::string hash = ScenarioFileHash(spec_.path);
  WriteFolder(result, hash);  // a batch of 4 trials, as spec_ says...
  std::ofstream(dir_ / "out" / "batch.json")
      << BatchManifestJson(ManifestOf(two, hash, result));  // ...no: of 1 trial
  const auto error_of = [&](const BatchSpec& spec, const std::string& h) {
    try {
      ReadResumableBatch(dir_ / "out", spec, h);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of(two, hash), "");
  EXPECT_NE(error_of(spec_, hash).find("batch.json: the folder holds another batch (the --trials"),
            std::string::npos);
  EXPECT_NE(error_of(two, "0000000000000000").find("the scenario file's contents differ"),
            std::string::npos);
  BatchSpec other_sets = two;
  other_sets.sets.push_back("seed=9");
  EXPECT_NE(error_of(other_sets, hash).find("the --set overrides differ"), std::string::npos);
  fs::remove(dir_ / "out" / "batch.json");
  EXPECT_NE(error_of(two, hash).find("batch.json: cannot read it"), std::string::npos);
}

TEST_F(BatchResumeTest, CheckpointsHoldOnlyFinishedTrials) {
  std::vector<size_t> seen;
  BatchSpec spec = spec_;
  spec.checkpoint_every_s = 0.0;  // at every progress call
  spec.run = [](const Scenario& s) {
    ::usleep(150 * 1000);  // long enough for the pool's progress calls in between
    return RunScenario(s);
  };
  spec.checkpoint = [&](const BatchResult& partial) {
    for (const TrialRecord& t : partial.trials) {
      if (t.done) {
        EXPECT_FALSE(t.summary.empty());
      }
    }
    seen.push_back(partial.DoneCount());
  };
  RunBatch(spec);
  ASSERT_FALSE(seen.empty());
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
  EXPECT_LT(seen.front(), 8u);
}

#ifdef SWARM3D_BINARY
// the command, killed: SIGTERM writes the trials done and exits 130, SIGKILL leaves the last
// checkpoint; --resume then ends in the bytes of an uninterrupted batch
TEST_F(BatchResumeTest, KilledCommandResumesToTheSameFolder) {
  // 16 rendezvous trials take about 3 s under the sanitizers: the signals land mid-batch
  const std::string base = "cd '" + dir_.string() + "' && exec '" SWARM3D_BINARY "' batch '" +
                           std::getenv("SWARM3D_SOURCE_DIR") +
                           "/scenarios/rendezvous.yaml' --trials 16 --jobs 2 --quiet";
  ASSERT_EQ(std::system((base + " --out whole >/dev/null 2>&1").c_str()), 0);
  for (const int signal : {SIGTERM, SIGKILL}) {
    const fs::path out = dir_ / ("cut" + std::to_string(signal));
    const std::string command = base + " --checkpoint 0.05 --out " + out.string() + " >/dev/null 2>&1";
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::usleep(1200 * 1000);
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const std::string resume = fs::exists(out) ? " --resume" : "";
    ASSERT_EQ(std::system((base + resume + " --out " + out.string() + " >/dev/null 2>&1").c_str()), 0);
    for (const char* file : {"trials.csv", "summary.json", "batch.json"}) {
      EXPECT_EQ(ReadAll(out / file), ReadAll(dir_ / "whole" / file)) << signal << " " << file;
    }
  }
}
#endif

}  // namespace
}  // namespace swarm3d::scenarios
