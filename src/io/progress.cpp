// The terminal output of a run: start banner, progress lines, their schedule and ETA.
#include "sisph/io/progress.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace sisph {

namespace {

template <class... A>
std::string printed(const char* format, A... args) {
  std::array<char, 256> buf{};
  const int n = std::snprintf(buf.data(), buf.size(), format, args...);
  return std::string(buf.data(), static_cast<std::size_t>(std::clamp(n, 0, 255)));
}

}  // namespace

std::string format_duration(double seconds) {
  if (!(seconds > 0.0)) return "0.0 s";  // negative, -0 and NaN alike
  if (seconds < 59.95) return printed("%.1f s", seconds);
  if (seconds < 3599.5) {
    const auto s = static_cast<long>(std::lround(seconds));
    return printed("%ld min %02ld s", s / 60, s % 60);
  }
  const auto m = static_cast<long>(std::lround(seconds / 60.0));
  return printed("%ld h %02ld min", m / 60, m % 60);
}

std::string format_progress(const ProgressLine& l) {
  const double percent =
      l.end_time > 0.0 ? std::clamp(100.0 * l.time / l.end_time, 0.0, 100.0) : 0.0;
  const std::string eta = l.eta < 0.0 ? std::string("--") : format_duration(l.eta);
  return printed("step %6ld  t %.5f s (%.1f %%)  dt %.3e s  PPE its %3d  elapsed %s  ETA %s",
                 l.step, l.time, percent, l.dt, l.ppe_iterations,
                 format_duration(l.elapsed).c_str(), eta.c_str());
}

ProgressClock::ProgressClock(double interval, std::size_t window)
    : interval_(interval), window_(std::max<std::size_t>(window, 1)) {}

void ProgressClock::start(double wall, double time) {
  samples_.assign(1, Sample{wall, time});
  first_ = true;
}

bool ProgressClock::due(double wall) const {
  return first_ || samples_.empty() || interval_ <= 0.0 || wall - samples_.back().wall >= interval_;
}

double ProgressClock::record(double wall, double time, double end_time) {
  samples_.push_back({wall, time});
  while (samples_.size() > window_ + 1) samples_.pop_front();
  first_ = false;
  const double remaining = std::max(0.0, end_time - time);
  if (remaining <= 0.0) return 0.0;
  const double simulated = samples_.back().time - samples_.front().time;
  const double waited = samples_.back().wall - samples_.front().wall;
  if (!(simulated > 0.0) || !(waited > 0.0)) return -1.0;
  return remaining * waited / simulated;
}

std::string format_banner(const RunBanner& b) {
  std::string s = "scene      " + b.scene_file + " (" + b.scene_name + ", " +
                  std::to_string(b.dimension) + "D), to t = " + printed("%.6g", b.end_time) +
                  " s\n";
  s += printed("particles  fluid %lld, wall %lld, body %lld, total %lld\n",
               static_cast<long long>(b.fluid), static_cast<long long>(b.wall),
               static_cast<long long>(b.body), static_cast<long long>(b.fluid + b.wall + b.body));
  s += "ranks      " + std::to_string(b.ranks) + "\n";
  s += "output     " + (b.output_dir.empty() ? std::string("none") : b.output_dir) + "\n";
  if (!b.restarted_from.empty())
    s += "restart    " + b.restarted_from + printed(" (t = %.6g s, step %ld)\n", b.time, b.step);
  return s;
}

}  // namespace sisph
