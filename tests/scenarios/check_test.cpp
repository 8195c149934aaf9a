// `swarm3d check`: finding scenario files, running cases on a pool (verdicts independent of the
// job count), the one-line and JUnit reports, and the binary's exit statuses end to end.
#include "scenarios/check.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/cli.h"
#include "scenarios/loader.h"
#include "tests/scenarios/test_dir.h"

namespace swarm3d::scenarios {
namespace {

namespace fs = std::filesystem;

using test_support::ReadAll;

// a 4-vehicle rendezvous that meets in a few rounds, with an expect: block
std::string Scenario4(const std::string& expect) {
  return "name: meet\nvehicles: {count: 4}\nregion: {size: [40, 40, 40]}\nstop: {max_rounds: 60}\n"
         "expect:\n" +
         expect;
}

class CheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test_support::FreshTestDir("swarm3d_check_");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void Write(const fs::path& name, const std::string& text) {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name) << text;
  }

  /// Runs the binary in dir_; returns the exit status, stdout in out and stderr in err.
  int Swarm3d(const std::string& args, std::string& out, std::string& err) {
    const std::string command = "cd '" + dir_.string() + "' && '" SWARM3D_BINARY "' " + args +
                                " >stdout.txt 2>stderr.txt";
    const int status = std::system(command.c_str());
    out = ReadAll(dir_ / "stdout.txt");
    err = ReadAll(dir_ / "stderr.txt");
    fs::remove(dir_ / "stdout.txt");
    fs::remove(dir_ / "stderr.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  CheckCase Case(const std::string& text, const std::string& path = "s.yaml") {
    Warnings warnings;
    return {path, {}, LoadScenarioString(text, path, {}, &warnings)};
  }

  fs::path dir_;
};

TEST_F(CheckTest, FindsScenarioFilesBelowFoldersSortedWithoutHiddenOnes) {
  Write("b.yaml", "");
  Write("a/z.yml", "");
  Write("a/c.yaml", "");
  Write(".hidden/x.yaml", "");
  Write("a/.y.yaml", "");
  Write("notes.txt", "");
  const std::string d = dir_.string();
  const std::vector<std::string> files = FindScenarioFiles({d + "/b.yaml", d});
  EXPECT_EQ(files, (std::vector<std::string>{d + "/b.yaml", d + "/a/c.yaml", d + "/a/z.yml"}));
  EXPECT_THROW(FindScenarioFiles({d + "/missing"}), UsageError);
}

TEST_F(CheckTest, VerdictsDoNotDependOnTheJobCount) {
  CheckSpec spec;
  spec.cases.push_back(Case(Scenario4("  seeds: 3\n  rounds: {max: 1000}\n"), "a.yaml"));
  spec.cases.push_back(
      Case("name: odd\ntrial: 5\n" + Scenario4("  seeds: 4\n  rounds: {min: 7}\n").substr(10),
           "b.yaml"));
  // a fake run: rounds = the trial index, so the verdicts are known
  spec.run = [](const Scenario& s) {
    RunResult r;
    r.summary = CommonSummaryPrototype();
    for (auto& [k, v] : r.summary) {
      if (k == "rounds") v = static_cast<int64_t>(s.world.trial);
    }
    return r;
  };
  spec.jobs = 1;
  const std::vector<CaseResult> one = RunCheck(spec);
  spec.jobs = 3;
  const std::vector<CaseResult> three = RunCheck(spec);
  ASSERT_EQ(one.size(), 2u);
  for (const auto* results : {&one, &three}) {
    EXPECT_TRUE((*results)[0].outcome.passed);
    EXPECT_FALSE((*results)[1].outcome.passed);  // trials 5 and 6 are below 7
    ASSERT_EQ((*results)[1].trials.size(), 4u);
    EXPECT_EQ((*results)[1].trials[3].trial, 8u);
    EXPECT_EQ((*results)[1].outcome.results[0].Text(), "rounds = 5 (min 7) in trial 5, 2 of 4 trials fail");
  }
  EXPECT_EQ(TrialsText(one[1]), "trials 5-8");
  const std::string line = CaseLine(one[1]);
  EXPECT_EQ(line.rfind("FAIL  b.yaml  rounds = 5 (min 7) in trial 5", 0), 0u) << line;
  EXPECT_NE(line.find("[seed 1, trial 5: swarm3d run b.yaml --set trial=5]"), std::string::npos)
      << line;
  EXPECT_EQ(CaseLine(one[0]).rfind("PASS  a.yaml  1 expectation, trials 0-2", 0), 0u);
}

TEST_F(CheckTest, JUnitReportCountsAndEscapes) {
  CheckSpec spec;
  spec.cases.push_back(Case(Scenario4("  rounds: {max: 1000}\n"), "ok.yaml"));
  spec.cases.push_back(Case(Scenario4("  rounds: {min: 1}\n"), "a&b<c>.yaml"));
  spec.cases.push_back(Case(Scenario4("  rounds: {min: 1}\n"), "err.yaml"));
  // a fake run that reports 0 rounds
  spec.run = [](const Scenario&) {
    RunResult r;
    r.summary = CommonSummaryPrototype();
    return r;
  };
  std::vector<CaseResult> results = RunCheck(spec);
  results[2].trials[0].ok = false;
  results[2].trials[0].error = "a \"bad\" run\x01";
  results[2].outcome = CheckExpectations(spec.cases[2].scenario.expect, results[2].trials);
  const std::string xml = JUnitXml(results, 1.5);
  EXPECT_NE(xml.find("<testsuites name=\"swarm3d check\" tests=\"3\" failures=\"1\" errors=\"1\" "
                     "time=\"1.500\">"),
            std::string::npos)
      << xml;
  EXPECT_NE(xml.find("classname=\"a&amp;b&lt;c&gt;.yaml\""), std::string::npos);
  EXPECT_NE(xml.find("<failure message=\"rounds = 0 (min 1)\" type=\"expectation\">"),
            std::string::npos)
      << xml;
  EXPECT_EQ(xml.find("<failure message=\"rounds"), xml.rfind("<failure"));
  EXPECT_NE(xml.find("<error message=\"trial 0 (seed 1): a &quot;bad&quot; run?\""),
            std::string::npos)
      << xml;
  EXPECT_EQ(xml.find('\x01'), std::string::npos);
}

TEST_F(CheckTest, BinaryExitsZeroOneOrTwoAndWritesJUnit) {
  Write("cases/meet.yaml", Scenario4("  seeds: 2\n  success: true\n  collisions: 0\n"
                                     "  rounds: {max: 60}\n  success_rate: {min: 1}\n"));
  Write("cases/plain.yaml", "name: plain\nvehicles: {count: 2}\n");
  std::string out, err;
  EXPECT_EQ(Swarm3d("check cases --quiet --jobs 2 --junit reports/junit.xml", out, err), 0) << err;
  EXPECT_EQ(out.rfind("PASS  cases/meet.yaml  4 expectations, trials 0-1", 0), 0u) << out;
  EXPECT_NE(out.find("check: 1 passed, 0 failed (1 file(s) without expect: skipped)"),
            std::string::npos)
      << out;
  ASSERT_TRUE(fs::exists(dir_ / "reports/junit.xml"));

  // an XML parser reads the report back (Python's, where installed)
  if (std::system("python3 -c 'import xml.etree.ElementTree' 2>/dev/null") == 0) {
    const std::string parse =
        "python3 -c \"import xml.etree.ElementTree as E; r = E.parse('" +
        (dir_ / "reports/junit.xml").string() +
        "').getroot(); c = r.find('testsuite').findall('testcase'); "
        "assert r.get('tests') == '1' and r.get('failures') == '0' and len(c) == 1; "
        "assert c[0].get('name') == 'meet (trials 0-1, seed 1)'\"";
    EXPECT_EQ(std::system(parse.c_str()), 0);
  }

  // a tightened bound fails with the figure and the seed to rerun
  EXPECT_EQ(Swarm3d("check cases/meet.yaml --quiet --set expect.rounds.max=2", out, err), 1);
  EXPECT_EQ(out.rfind("FAIL  cases/meet.yaml  rounds = ", 0), 0u) << out;
  EXPECT_NE(out.find("(max 2) in trial 0, 2 of 2 trials fail"), std::string::npos) << out;
  EXPECT_NE(out.find("[seed 1, trial 0: swarm3d run cases/meet.yaml --set trial=0]"),
            std::string::npos)
      << out;

  // bad input: nothing runs, one line, exit 2
  Write("bad/b.yaml", Scenario4("  occupancy: {min: 1}\n"));
  EXPECT_EQ(Swarm3d("check bad cases --quiet", out, err), 2);
  EXPECT_EQ(out, "");
  EXPECT_EQ(err.rfind("bad/b.yaml:6: expect.occupancy: not a summary key", 0), 0u) << err;
  EXPECT_EQ(Swarm3d("check cases/plain.yaml", out, err), 2);
  EXPECT_EQ(err, "cases/plain.yaml: no expect: block, nothing to check\n");
  EXPECT_EQ(Swarm3d("check nowhere", out, err), 2);
  EXPECT_EQ(err.rfind("swarm3d: nowhere: no such file or folder", 0), 0u) << err;
  EXPECT_EQ(Swarm3d("check", out, err), 2);
  Write("file", "");
  EXPECT_NE(Swarm3d("check cases/meet.yaml --quiet --junit file/junit.xml", out, err), 0);
  EXPECT_EQ(out, "");  // refused before any run
}

TEST_F(CheckTest, JsonFormatListsEveryExpectation) {
  Write("meet.yaml", Scenario4("  success: true\n  rounds: {max: 1}\n"));
  std::string out, err;
  EXPECT_EQ(Swarm3d("check meet.yaml --quiet --format json", out, err), 1);
  EXPECT_NE(out.find("\"passed\": 0"), std::string::npos) << out;
  EXPECT_NE(out.find("\"key\": \"success\""), std::string::npos);
  EXPECT_NE(out.find("\"rerun\": \"swarm3d run meet.yaml --set trial=0\""), std::string::npos);
}

}  // namespace
}  // namespace swarm3d::scenarios
