#pragma once
/// What a run prints on the terminal while it goes: the start banner, and progress lines on a
/// wall-time schedule with an ETA from the recent rate of simulated time per wall second. Pure
/// text and arithmetic (no MPI): the solver's recorder decides on rank 0 and prints.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

namespace sisph {

/// Wall seconds as text: "4.2 s" under a minute, "3 min 07 s" under an hour, "2 h 05 min" above;
/// negative values (and -0) print as "0.0 s".
std::string format_duration(double seconds);

/// One progress line's numbers.
struct ProgressLine {
  long step = 0;
  double time = 0.0;      ///< simulated time [s]
  double end_time = 0.0;  ///< the scene's time.end [s]
  double dt = 0.0;        ///< the last step [s]
  int ppe_iterations = 0;
  double elapsed = 0.0;  ///< wall seconds since the run started
  double eta = -1.0;     ///< wall seconds still to go; < 0: not known yet
};

/// "step    120  t 0.05000 s (6.2 %)  dt 4.167e-04 s  PPE its  12  elapsed 3.1 s  ETA 47.0 s",
/// with "ETA --" while the ETA is unknown.
std::string format_progress(const ProgressLine& line);

/// When progress lines are due and the ETA they show. The first line comes after the first step,
/// then one whenever `interval` wall seconds have passed since the last (0: after every step).
/// The ETA divides the simulated time still to go by the rate over the last `window` lines (the
/// start counts as a line), so it follows a run that slows down or speeds up.
class ProgressClock {
 public:
  explicit ProgressClock(double interval = 5.0, std::size_t window = 10);
  /// The run starts (or restarts) at wall time `wall`, simulated time `time`.
  void start(double wall, double time);
  [[nodiscard]] bool due(double wall) const;
  /// A line is printed at (wall, time): returns its ETA [wall s] to `end_time`, < 0 if unknown
  /// (no simulated time has passed over the window).
  double record(double wall, double time, double end_time);

 private:
  struct Sample {
    double wall, time;
  };
  double interval_;
  std::size_t window_;
  std::deque<Sample> samples_;  ///< the start and the lines since, the last window + 1
  bool first_ = true;           ///< no line since the start
};

/// The start banner's facts.
struct RunBanner {
  std::string scene_file, scene_name, output_dir, restarted_from;
  int dimension = 2, ranks = 1;
  std::int64_t fluid = 0, wall = 0, body = 0;
  double time = 0.0, end_time = 0.0;
  long step = 0;
};

/// Lines of "key  value": the scene (file, name, dimension, end time), the particles by kind,
/// the ranks, the output folder ("none" when empty) and, after a restart, the checkpoint with
/// its time and step. Ends with a line break.
std::string format_banner(const RunBanner& b);

}  // namespace sisph
