// SPDX-License-Identifier: MIT
// Progress of long work (benchmark runs, planner runs, figures): a redrawn bar on a terminal, plain
// lines otherwise (CI logs, pipes), nothing when silenced.
#pragma once

#include <cstddef>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>

namespace auvplan {

/// How a Progress shows itself.
enum class ProgressStyle {
  kAuto,    // kBar when the stream is a terminal, kLines otherwise
  kBar,     // one line redrawn in place with '\r' (a terminal)
  kLines,   // a plain line at every tenth of the work (every step when there are <= 20)
  kSilent,  // nothing, not even the final line
};

/// Settings of a Progress.
struct ProgressOptions {
  ProgressStyle style = ProgressStyle::kAuto;  // see ProgressStyle
  std::FILE* out = stderr;                     // stream written to; must outlive the Progress
  int width = 100;                             // line width in columns for kBar, >= 40
  double redraw_interval_s = 0.1;              // least time between two bar redraws, seconds
  std::function<double()> clock{};             // seconds since any fixed origin; empty = steady
                                               // clock (tests inject their own)
};

/// Whether `stream` is a terminal (isatty on its descriptor).
bool is_terminal(std::FILE* stream);

/// A duration for people: "0.42 s", "12.3 s", "2 min 05 s", "1 h 02 min". Negative values count as
/// 0.
std::string format_duration(double seconds);

/// Progress of `total` steps of one task, named `label` ("bench", "plan paper-exp1").
/// Thread-safe: advance() may be called from worker threads (each call is serialised).
/// Lines look like "bench: 144/1440 (10%) 3.2 s, 28.8 s left sphere/small"; the bar like
/// "bench [######......] 144/1440  10% 3.2 s, 28.8 s left  sphere/small", cut to the width. The
/// time left extrapolates the steps so far; the percentage is rounded and reads 100 only when done.
class Progress {
 public:
  /// Starts the clock. `total` may be 0 (finish() alone then reports the time).
  Progress(std::string label, std::size_t total, ProgressOptions options = {});
  /// Ends a bar line that finish() did not end, so later output starts on a fresh line.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// Marks `steps` more steps done; `detail` names what just finished (shown, may be empty).
  /// Steps beyond the total are clamped to it.
  void advance(std::string_view detail = {}, std::size_t steps = 1);

  /// Ends the task: clears the bar and prints "LABEL: done in T" plus ", SUMMARY" when given.
  /// Later calls of advance() or finish() do nothing.
  void finish(std::string_view summary = {});

  /// Seconds since construction.
  double elapsed_seconds() const;
  /// Steps done so far.
  std::size_t done() const;
  /// The style actually used (kAuto resolved).
  ProgressStyle style() const { return style_; }

 private:
  double now() const;
  int percent() const;            // of the steps done, rounded, 100 only when all are done
  std::string time_left() const;  // ", 28.8 s left", or "" before the first step and at the end
  void draw_bar(std::string_view detail);
  void write_line(std::string_view detail);

  std::string label_;
  std::size_t total_;
  ProgressOptions options_;
  ProgressStyle style_;
  double start_s_;
  double last_draw_s_ = -1e300;
  std::size_t done_ = 0;
  std::size_t next_line_at_ = 1;  // kLines: the next step count that prints a line
  bool bar_open_ = false;         // a bar is drawn and its line not yet ended
  bool finished_ = false;
  mutable std::mutex mutex_;
};

}  // namespace auvplan
