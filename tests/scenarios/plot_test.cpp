// Run and batch plots: gnuplot draws the headline metric into a PNG of the expected size, the
// scratch files go, and paths with quotes survive. Skipped where gnuplot is not installed.
#include "scenarios/plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "tests/scenarios/test_dir.h"

#ifdef SWARM3D_HAVE_RENDER
#include "render/png_writer.h"
#endif

namespace swarm3d::scenarios {
namespace {

namespace fs = std::filesystem;

class PlotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!HaveGnuplot()) GTEST_SKIP() << "gnuplot is not installed";
    // a quote and a space in the folder, as a user's --out may have
    dir_ = test_support::FreshTestDir("swarm3d plot's ");
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  // only png is left in the folder
  void ExpectOnly(const std::string& png) {
    int entries = 0;
    for (const auto& e : fs::directory_iterator(dir_)) {
      ++entries;
      EXPECT_EQ(e.path().filename(), png);
    }
    EXPECT_EQ(entries, 1);
#ifdef SWARM3D_HAVE_RENDER
    const render::Image image = render::ReadPng((dir_ / png).string());
    EXPECT_EQ(image.width, 960);
    EXPECT_EQ(image.height, 540);
#endif
  }

  fs::path dir_;
};

RunResult CoverageLikeRun() {
  RunResult r;
  r.columns = CommonColumns();
  r.columns.push_back("occupancy_pct");
  for (int i = 1; i <= 20; ++i) {
    std::vector<double> row(r.columns.size(), 0.0);
    row[0] = i;
    row[1] = 0.5 * i;
    row.back() = 5.0 * i;
    r.rows.push_back(row);
  }
  r.summary = {{"seed", int64_t{1}}, {"trial", int64_t{0}}};
  r.rounds = 20;
  r.success = true;
  r.stop_reason = "finished";
  r.headline = {"occupancy_pct", "occupied (%)", false, false, "rounds_to_full"};
  return r;
}

TEST(GnuplotQuote, DoublesSingleQuotes) {
  EXPECT_EQ(GnuplotQuote("a'b"), "'a''b'");
  EXPECT_EQ(GnuplotQuote("x\ny"), "'x y'");
}

TEST_F(PlotTest, RunPlotIsAPngAndLeavesNoScratchFiles) {
  EXPECT_EQ(PlotRun(CoverageLikeRun(), "cov_scenario", dir_ / "metrics.png"), "");
  ExpectOnly("metrics.png");
}

#ifdef SWARM3D_HAVE_RENDER
// pixels of the thesis mark's red (#c0392b)
int RedPixels(const fs::path& png) {
  const render::Image image = render::ReadPng(png.string());
  int red = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* p = image.Pixel(x, y);
      red += p[0] > 150 && p[1] < 90 && p[2] < 80 ? 1 : 0;
    }
  }
  return red;
}

TEST_F(PlotTest, TheThesisFigureIsMarkedWhereThereIsOne) {
  RunResult r = CoverageLikeRun();
  EXPECT_EQ(PlotRun(r, "cov", dir_ / "metrics.png"), "");
  EXPECT_EQ(RedPixels(dir_ / "metrics.png"), 0);
  // beyond the run's last round: the x axis widens to show it
  r.headline.thesis_x = 28;
  r.headline.thesis_label = "thesis: full after 17 steps";
  EXPECT_EQ(PlotRun(r, "cov", dir_ / "metrics.png"), "");
  EXPECT_GT(RedPixels(dir_ / "metrics.png"), 200);  // a dashed line across the plot and its label
}
#endif

TEST_F(PlotTest, RunWithoutTheHeadlineColumnSaysWhy) {
  RunResult r = CoverageLikeRun();
  r.headline.column = "missing_column";
  EXPECT_EQ(PlotRun(r, "x", dir_ / "metrics.png"), "no metric column to plot");
  r = CoverageLikeRun();
  r.rows.clear();
  EXPECT_NE(PlotRun(r, "x", dir_ / "metrics.png"), "");
  EXPECT_FALSE(fs::exists(dir_ / "metrics.png"));
}

TEST_F(PlotTest, TrialsPlotCountsTrialsThatNeverGotThere) {
  BatchResult b;
  b.name = "b";
  b.variants = {Variant{"comms.range=10", {"comms.range=10"}}, Variant{"comms.range=20", {}}};
  b.headline.summary_key = "rounds_to_full";
  for (size_t v = 0; v < 2; ++v) {
    for (int t = 0; t < 5; ++t) {
      TrialRecord r;
      r.variant = v;
      r.trial = t;
      r.ok = true;
      r.summary = {{"rounds_to_full", int64_t{t == 4 ? -1 : 10 * (t + 1)}}};
      b.trials.push_back(r);
    }
  }
  EXPECT_EQ(PlotTrials(b, dir_ / "trials.png"), "");
  ExpectOnly("trials.png");
  b.headline.summary_key = "";
  EXPECT_NE(PlotTrials(b, dir_ / "none.png"), "");
}

}  // namespace
}  // namespace swarm3d::scenarios
