// The terminal's progress lines and banner (sisph/io/progress.hpp): the line's exact text, the
// durations, never a negative ETA, the wall-time schedule with its first line after the first
// step, and the ETA from the recent rate rather than the run's mean.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sisph/io/progress.hpp"

namespace {

using sisph::format_banner;
using sisph::format_duration;
using sisph::format_progress;
using sisph::ProgressClock;
using sisph::ProgressLine;

TEST(Progress, LineFormat) {
  ProgressLine l;
  l.step = 120;
  l.time = 0.05;
  l.end_time = 1.0;
  l.dt = 4.1666e-4;
  l.ppe_iterations = 12;
  l.elapsed = 3.14;
  l.eta = 47.04;
  EXPECT_EQ(format_progress(l),
            "step    120  t 0.05000 s (5.0 %)  dt 4.167e-04 s  PPE its  12  elapsed 3.1 s  "
            "ETA 47.0 s");
  l.eta = -1.0;
  EXPECT_EQ(format_progress(l).substr(format_progress(l).size() - 8), "  ETA --");
  l.time = 1.0;
  l.eta = 0.0;
  const std::string last = format_progress(l);
  EXPECT_NE(last.find("(100.0 %)"), std::string::npos) << last;
  EXPECT_EQ(last.substr(last.size() - 9), "ETA 0.0 s") << last;
}

TEST(Progress, Durations) {
  EXPECT_EQ(format_duration(0.0), "0.0 s");
  EXPECT_EQ(format_duration(-0.0), "0.0 s");
  EXPECT_EQ(format_duration(-3.0), "0.0 s");
  EXPECT_EQ(format_duration(std::nan("")), "0.0 s");
  EXPECT_EQ(format_duration(4.25), "4.2 s");
  EXPECT_EQ(format_duration(59.9), "59.9 s");
  EXPECT_EQ(format_duration(59.96), "1 min 00 s");
  EXPECT_EQ(format_duration(187.0), "3 min 07 s");
  EXPECT_EQ(format_duration(3599.6), "1 h 00 min");
  EXPECT_EQ(format_duration(2 * 3600.0 + 5 * 60.0 + 10.0), "2 h 05 min");
}

TEST(Progress, FirstLineAfterFirstStepThenEveryInterval) {
  ProgressClock c(5.0);
  c.start(100.0, 0.0);
  EXPECT_TRUE(c.due(100.1));  // the first step's line
  c.record(100.1, 0.001, 1.0);
  EXPECT_FALSE(c.due(104.0));
  EXPECT_TRUE(c.due(105.1));
  c.record(105.1, 0.05, 1.0);
  EXPECT_FALSE(c.due(110.0));
  EXPECT_TRUE(c.due(110.2));
  // A restart starts the schedule anew.
  c.start(200.0, 0.5);
  EXPECT_TRUE(c.due(200.0));
  ProgressClock every(0.0);
  every.start(0.0, 0.0);
  every.record(1.0, 0.1, 1.0);
  EXPECT_TRUE(every.due(1.0));
}

TEST(Progress, EtaFromRecentRateNeverNegative) {
  ProgressClock c(1.0, 3);
  c.start(0.0, 0.0);
  // No simulated time yet: unknown.
  EXPECT_LT(c.record(1.0, 0.0, 10.0), 0.0);
  // 1 s of simulated time per wall second so far: 8 s to go.
  EXPECT_DOUBLE_EQ(c.record(2.0, 2.0, 10.0), 8.0);
  // The run slows to 0.1 s per wall second; after 3 lines at that rate the window holds only
  // them, and the ETA is the slow rate's.
  c.record(3.0, 2.1, 10.0);
  c.record(4.0, 2.2, 10.0);
  const double eta = c.record(5.0, 2.3, 10.0);
  EXPECT_NEAR(eta, 77.0, 1e-9);
  // At or past the end: 0, never negative.
  EXPECT_EQ(c.record(6.0, 10.0, 10.0), 0.0);
  EXPECT_EQ(c.record(7.0, 10.0 + 1e-12, 10.0), 0.0);
}

TEST(Progress, Banner) {
  sisph::RunBanner b;
  b.scene_file = "inputs/dambreak_2d.yaml";
  b.scene_name = "dambreak_2d";
  b.output_dir = "out/dambreak_2d";
  b.dimension = 2;
  b.ranks = 4;
  b.fluid = 5000;
  b.wall = 1234;
  b.body = 10;
  b.end_time = 0.8;
  EXPECT_EQ(format_banner(b),
            "scene      inputs/dambreak_2d.yaml (dambreak_2d, 2D), to t = 0.8 s\n"
            "particles  fluid 5000, wall 1234, body 10, total 6244\n"
            "ranks      4\n"
            "output     out/dambreak_2d\n");
  b.output_dir.clear();
  b.restarted_from = "out/dambreak_2d/checkpoint.h5";
  b.time = 0.25;
  b.step = 600;
  const std::string s = format_banner(b);
  EXPECT_NE(s.find("output     none\n"), std::string::npos) << s;
  EXPECT_NE(s.find("restart    out/dambreak_2d/checkpoint.h5 (t = 0.25 s, step 600)\n"),
            std::string::npos)
      << s;
}

}  // namespace
