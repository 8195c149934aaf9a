// End-to-end tests of `swarm3d run` and `swarm3d algorithms`: the built binary for exit statuses
// and what lands on disk, CmdRun in-process for a full run's outputs.
#include <gtest/gtest.h>
#include <signal.h>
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
#include "tests/scenarios/test_dir.h"

namespace swarm3d::scenarios {
namespace {

namespace fs = std::filesystem;

using test_support::ReadAll;

/// A fresh working folder per test, removed at the end.
class CmdRunTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test_support::FreshTestDir("swarm3d_cmd_run_"); }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs the swarm3d binary in dir_ with args; returns its exit status, stderr in err.
  int Swarm3d(const std::string& args, std::string& err) {
    const std::string command =
        "cd '" + dir_.string() + "' && '" SWARM3D_BINARY "' " + args + " >stdout.txt 2>stderr.txt";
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

TEST_F(CmdRunTest, PlotFlagWritesMetricsPngBesideTheNumbers) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  Write("meet.yaml", "name: meet\nvehicles: {count: 4}\nregion: {size: [40, 40, 40]}\n");
  std::string err;
  EXPECT_EQ(Swarm3d("run meet.yaml --quiet --plot --out run", err), 0) << err;
  EXPECT_TRUE(fs::exists(dir_ / "run/metrics.png"));
  EXPECT_TRUE(fs::exists(dir_ / "run/summary.json"));
  EXPECT_EQ(err, "");
  // a rerun without --plot replaces the whole folder: no stale plot
  EXPECT_EQ(Swarm3d("run meet.yaml --quiet --out run", err), 0) << err;
  EXPECT_FALSE(fs::exists(dir_ / "run/metrics.png"));
  EXPECT_EQ(Swarm3d("batch meet.yaml --trials 3 --jobs 2 --quiet --plot --out batch", err), 0)
      << err;
  EXPECT_TRUE(fs::exists(dir_ / "batch/trials.png"));
}

TEST_F(CmdRunTest, ContactSheetFlagWritesFramesPngAndImpliesFrames) {
  Write("meet.yaml",
        "name: meet\nvehicles: {count: 4}\nregion: {size: [40, 40, 40]}\n"
        "render: {size: [160, 96]}\nstop: {max_rounds: 30}\n");
  std::string err;
  ASSERT_EQ(Swarm3d("run meet.yaml --quiet --contact-sheet --out run", err), 0) << err;
  EXPECT_TRUE(fs::exists(dir_ / "run/frames/frame_000001.png"));
  ASSERT_TRUE(fs::exists(dir_ / "run/frames.png"));
  // a rerun without it replaces the folder whole: no stale sheet
  ASSERT_EQ(Swarm3d("run meet.yaml --quiet --out run", err), 0) << err;
  EXPECT_FALSE(fs::exists(dir_ / "run/frames.png"));
}

TEST_F(CmdRunTest, VideoFlagEncodesRunMp4WithTheRealFfmpeg) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ffmpeg";
  Write("meet.yaml",
        "name: meet\nvehicles: {count: 4}\nregion: {size: [40, 40, 40]}\n"
        "render: {size: [160, 96]}\nstop: {max_rounds: 20}\n");
  std::string err;
  ASSERT_EQ(Swarm3d("run meet.yaml --quiet --video --out run", err), 0) << err;
  ASSERT_TRUE(fs::exists(dir_ / "run/run.mp4")) << err;
  // an MP4 starts with its ftyp box
  const std::string mp4 = ReadAll(dir_ / "run/run.mp4");
  ASSERT_GT(mp4.size(), 100u);
  EXPECT_EQ(mp4.substr(4, 4), "ftyp");
}

TEST_F(CmdRunTest, ReproduceWritesItsFolderAsAUnit) {
  const std::string scenarios = std::string(std::getenv("SWARM3D_SOURCE_DIR")) + "/scenarios";
  const std::string command =
      "reproduce --trials 1 --only formation --jobs 2 --quiet --out rep "
      "--scenarios '" +
      scenarios + "'";
  std::string err;
  ASSERT_EQ(Swarm3d(command, err), 0) << err;
  EXPECT_TRUE(fs::exists(dir_ / "rep/REPORT.md"));
  EXPECT_TRUE(fs::exists(dir_ / "rep/results.json"));
  // a second report replaces the first whole, and leaves no staging folder beside it
  ASSERT_EQ(Swarm3d(command, err), 0) << err;
  EXPECT_EQ(Entries(), 1);
  // a folder holding someone else's file is refused, the file kept
  Write("rep/mine.txt", "keep");
  EXPECT_NE(Swarm3d(command, err), 0);
  EXPECT_NE(err.find("mine.txt"), std::string::npos) << err;
  EXPECT_EQ(ReadAll(dir_ / "rep/mine.txt"), "keep");
}

TEST_F(CmdRunTest, ReproduceResumeRunsOnlyTheCasesAKillLeftUndone) {
  const std::string scenarios = std::string(std::getenv("SWARM3D_SOURCE_DIR")) + "/scenarios";
  const std::string command = "reproduce --trials 1 --only formation --jobs 2 --out rep --scenarios '" +
                              scenarios + "'";
  std::string err;
  ASSERT_EQ(Swarm3d(command + " --quiet", err), 0) << err;
  const std::string report = ReadAll(dir_ / "rep/REPORT.md");
  // every case's trials are in the report's folder, none left beside it
  std::vector<fs::path> cases;
  for (const auto& e : fs::directory_iterator(dir_ / "rep/batches/formation")) cases.push_back(e.path());
  std::sort(cases.begin(), cases.end());
  ASSERT_GE(cases.size(), 2u);
  for (const fs::path& c : cases) EXPECT_TRUE(fs::exists(c / "trials.csv")) << c;
  EXPECT_FALSE(fs::exists(dir_ / "rep.batches"));
  // a kill after the first case: its folder is beside the report, the others were never written
  fs::create_directories(dir_ / "rep.batches/formation");
  fs::copy(cases[0], dir_ / "rep.batches/formation" / cases[0].filename(), fs::copy_options::recursive);
  fs::remove_all(dir_ / "rep/batches");
  // without --resume, the trials a kill left are not thrown away
  EXPECT_NE(Swarm3d(command + " --quiet", err), 0);
  EXPECT_NE(err.find("rep.batches/ holds the trials of a reproduce that did not finish"),
            std::string::npos)
      << err;
  ASSERT_EQ(Swarm3d(command + " --resume", err), 0) << err;
  EXPECT_NE(err.find(cases[0].filename().string() + ": kept 1 of 1 trials"), std::string::npos) << err;
  EXPECT_EQ(err.find(cases[1].filename().string() + ": kept 1 of 1 trials"), std::string::npos) << err;
  EXPECT_EQ(ReadAll(dir_ / "rep/REPORT.md"), report);
  // a finished report's cases are kept by --resume: nothing runs again
  ASSERT_EQ(Swarm3d(command + " --resume", err), 0) << err;
  for (const fs::path& c : cases) {
    EXPECT_NE(err.find(c.filename().string() + ": kept 1 of 1 trials"), std::string::npos) << err;
  }
  EXPECT_EQ(ReadAll(dir_ / "rep/REPORT.md"), report);
  // a resume asked of other trials names the case folder and the reason
  EXPECT_NE(Swarm3d("reproduce --trials 2 --only formation --out rep --resume --quiet --scenarios '" +
                        scenarios + "'",
                    err),
            0);
  EXPECT_NE(err.find("--trials counts differ"), std::string::npos) << err;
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
  EXPECT_EQ(err, "missing.yaml: no such file\n");
  EXPECT_EQ(Swarm3d("frobnicate", err), 2);
  EXPECT_EQ(Swarm3d("run ok.yaml --threads 0", err), 2);
  EXPECT_EQ(err, "swarm3d run: --threads: must be in 1..1024 (got 0)\n");
  EXPECT_EQ(Swarm3d("batch ok.yaml --trials 2 --threads 5000", err), 2);
  EXPECT_NE(err.find("--threads: must be in 1..1024 (got 5000)"), std::string::npos) << err;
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
  std::vector<std::string> args = {file,     "--out", out,     "--quiet",
                                   "--seed", "3",     "--set", "stop.max_rounds=5"};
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

// The output folder is a unit: a rerun replaces it whole (no old frames beside a run without
// any, no old metrics.csv beside a run that writes none), nothing is left beside it, and a folder
// holding files no run wrote is refused rather than replaced.
TEST_F(CmdRunTest, OutputFolderHoldsExactlyOneRun) {
  Write("ok.yaml",
        "name: ok\nvehicles: {count: 2}\nstop: {max_rounds: 2}\n"
        "render: {size: [32, 24]}\n");
  std::string err;
  ASSERT_EQ(Swarm3d("run ok.yaml --quiet --out o --frames", err), 0) << err;
  ASSERT_TRUE(fs::exists(dir_ / "o" / "frames"));
  ASSERT_TRUE(fs::exists(dir_ / "o" / "metrics.csv"));
  // a rerun without frames and without metrics: only its summary remains
  ASSERT_EQ(Swarm3d("run ok.yaml --quiet --out o --set output.metrics=false", err), 0) << err;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "frames"));
  EXPECT_FALSE(fs::exists(dir_ / "o" / "metrics.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "o" / "summary.json"));
  EXPECT_EQ(Entries(), 2);  // ok.yaml and o: no staging folder left beside it
  // a folder with someone else's file is not replaced
  fs::create_directories(dir_ / "mine");
  Write("mine/notes.txt", "keep me\n");
  EXPECT_EQ(Swarm3d("run ok.yaml --quiet --out mine", err), 1);
  EXPECT_NE(err.find("notes.txt"), std::string::npos) << err;
  EXPECT_EQ(ReadAll(dir_ / "mine" / "notes.txt"), "keep me\n");
  EXPECT_EQ(Swarm3d("run ok.yaml --quiet --out .", err), 1);
}

// batch writes its folder as a unit too: a rerun replaces it whole, a foreign folder is refused,
// and an empty --out is a usage error (it used to mean the default folder)
TEST_F(CmdRunTest, BatchFolderHoldsExactlyOneBatch) {
  Write("ok.yaml", "name: ok\nvehicles: {count: 2}\nstop: {max_rounds: 2}\n");
  std::string err;
  ASSERT_EQ(Swarm3d("batch ok.yaml --trials 2 --quiet --out b", err), 0) << err;
  Write("b/trials.csv", "stale\n");
  ASSERT_EQ(Swarm3d("batch ok.yaml --trials 3 --quiet --out b", err), 0) << err;
  const std::string csv = ReadAll(dir_ / "b" / "trials.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4) << csv;  // header + 3 trials
  EXPECT_EQ(Entries(), 2);                                        // ok.yaml and b
  fs::create_directories(dir_ / "mine");
  Write("mine/notes.txt", "keep me\n");
  EXPECT_EQ(Swarm3d("batch ok.yaml --trials 1 --quiet --out mine", err), 1);
  EXPECT_EQ(ReadAll(dir_ / "mine" / "notes.txt"), "keep me\n");
  EXPECT_EQ(Swarm3d("batch ok.yaml --trials 1 --quiet --out ''", err), 2);
}

// SIGTERM (and SIGINT) stop a run at the next tick; the folder then holds that run, complete,
// with stop_reason "interrupted" and exit 130. SIGKILL leaves the previous run whole; the next
// run removes the staging folder the killed one left.
TEST_F(CmdRunTest, InterruptedAndKilledRunsLeaveOneWholeRun) {
  // four vehicles out of range of each other never meet: the run goes on until stopped
  Write("long.yaml",
        "name: long\nvehicles: {count: 4}\ncomms: {range: 1}\n"
        "stop: {max_rounds: 100000000, max_seconds: 1e7, no_progress_s: 1e7}\n");
  Write("short.yaml", "name: short\nvehicles: {count: 2}\nstop: {max_rounds: 2}\n");
  std::string err;
  ASSERT_EQ(Swarm3d("run short.yaml --quiet --out o", err), 0) << err;
  std::string before = ReadAll(dir_ / "o" / "summary.json");
  for (const int signal : {SIGTERM, SIGKILL}) {
    const std::string command = "cd '" + dir_.string() +
                                "' && exec '" SWARM3D_BINARY
                                "' run long.yaml --quiet --out o >/dev/null 2>&1";
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::usleep(2000 * 1000);  // well into the run, even under sanitizers
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    const std::string summary = ReadAll(dir_ / "o" / "summary.json");
    if (signal == SIGTERM) {
      ASSERT_TRUE(WIFEXITED(status));
      EXPECT_EQ(WEXITSTATUS(status), 130);
      EXPECT_NE(summary.find("\"stop_reason\": \"interrupted\""), std::string::npos) << summary;
      EXPECT_NE(summary.find("\"scenario\": \"long\""), std::string::npos);
      EXPECT_TRUE(fs::exists(dir_ / "o" / "metrics.csv"));
      ASSERT_EQ(Swarm3d("run short.yaml --quiet --out o", err), 0) << err;
      before = ReadAll(dir_ / "o" / "summary.json");
    } else {
      EXPECT_TRUE(WIFSIGNALED(status));
      EXPECT_EQ(summary, before) << "a killed run must leave the previous run whole";
      EXPECT_EQ(Entries(), 4);  // the yamls, o, the killed run's staging folder
      ASSERT_EQ(Swarm3d("run short.yaml --quiet --out o", err), 0) << err;
      EXPECT_EQ(Entries(), 3) << "the next run removes what the killed one left";
    }
  }
}

}  // namespace
}  // namespace swarm3d::scenarios
