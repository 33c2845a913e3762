// SPDX-License-Identifier: MIT
#include "core/progress.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

namespace auvplan {
namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Lines mode prints at every tenth of the work: the first step count at or beyond the next tenth.
std::size_t next_tenth(std::size_t done, std::size_t total) {
  if (total <= 20) return done + 1;
  const std::size_t tenth = (done * 10) / total + 1;
  return (tenth * total + 9) / 10;
}

}  // namespace

bool is_terminal(std::FILE* stream) { return stream != nullptr && isatty(fileno(stream)) == 1; }

std::string format_duration(double seconds) {
  if (!(seconds > 0.0)) seconds = 0.0;
  if (seconds < 10.0) return fmt::format("{:.2f} s", seconds);
  if (seconds < 60.0) return fmt::format("{:.1f} s", seconds);
  const auto whole = static_cast<long long>(std::llround(seconds));
  if (whole < 3600) return fmt::format("{} min {:02} s", whole / 60, whole % 60);
  return fmt::format("{} h {:02} min", whole / 3600, (whole % 3600) / 60);
}

Progress::Progress(std::string label, std::size_t total, ProgressOptions options)
    : label_(std::move(label)), total_(total), options_(std::move(options)) {
  style_ = options_.style;
  if (style_ == ProgressStyle::kAuto) {
    style_ = is_terminal(options_.out) ? ProgressStyle::kBar : ProgressStyle::kLines;
  }
  if (options_.out == nullptr) style_ = ProgressStyle::kSilent;
  options_.width = std::max(options_.width, 40);
  start_s_ = now();
  next_line_at_ = next_tenth(0, total_);
}

Progress::~Progress() {
  const std::lock_guard lock(mutex_);
  if (bar_open_) {
    std::fputc('\n', options_.out);
    std::fflush(options_.out);
  }
}

double Progress::now() const { return options_.clock ? options_.clock() : steady_seconds(); }

double Progress::elapsed_seconds() const { return now() - start_s_; }

std::size_t Progress::done() const {
  const std::lock_guard lock(mutex_);
  return done_;
}

void Progress::advance(std::string_view detail, std::size_t steps) {
  const std::lock_guard lock(mutex_);
  if (finished_) return;
  done_ = std::min(total_, done_ + steps);
  switch (style_) {
    case ProgressStyle::kBar: {
      const double t = now();
      // Redraw at most every redraw_interval_s, but always show the last step.
      if (t - last_draw_s_ >= options_.redraw_interval_s || done_ == total_) {
        last_draw_s_ = t;
        draw_bar(detail);
      }
      break;
    }
    case ProgressStyle::kLines:
      if (done_ >= next_line_at_) {
        write_line(detail);
        next_line_at_ = next_tenth(done_, total_);
      }
      break;
    case ProgressStyle::kAuto:
    case ProgressStyle::kSilent:
      break;
  }
}

int Progress::percent() const {
  if (total_ == 0 || done_ >= total_) return 100;
  // Rounded (1/6 shows 17 %), but 100 % only once everything is done.
  const auto p = static_cast<int>(
      std::lround(100.0 * static_cast<double>(done_) / static_cast<double>(total_)));
  return std::min(p, 99);
}

std::string Progress::time_left() const {
  if (done_ == 0 || done_ >= total_) return {};
  // The steps so far predict the rest: elapsed × remaining / done.
  const double left =
      elapsed_seconds() * static_cast<double>(total_ - done_) / static_cast<double>(done_);
  return fmt::format(", {} left", format_duration(left));
}

void Progress::write_line(std::string_view detail) {
  std::string line = fmt::format("{}: {}/{} ({}%) {}{}", label_, done_, total_, percent(),
                                 format_duration(elapsed_seconds()), time_left());
  if (!detail.empty()) line += fmt::format(" {}", detail);
  line += '\n';
  std::fputs(line.c_str(), options_.out);
  std::fflush(options_.out);
}

void Progress::draw_bar(std::string_view detail) {
  constexpr int kBarCells = 24;
  const double fraction =
      total_ == 0 ? 1.0 : static_cast<double>(done_) / static_cast<double>(total_);
  const auto filled = static_cast<int>(fraction * kBarCells);
  std::string line = fmt::format("{} [{}{}] {}/{} {:3}% {}{}", label_, std::string(filled, '#'),
                                 std::string(kBarCells - filled, '.'), done_, total_, percent(),
                                 format_duration(elapsed_seconds()), time_left());
  if (!detail.empty()) line += fmt::format("  {}", detail);
  // One column is kept free: writing the last column makes some terminals wrap.
  const auto width = static_cast<std::size_t>(options_.width - 1);
  if (line.size() > width) line.resize(width);
  // \r returns to the line's start, ESC[K erases what a longer previous bar left behind.
  std::fputs(("\r" + line + "\x1b[K").c_str(), options_.out);
  std::fflush(options_.out);
  bar_open_ = true;
}

void Progress::finish(std::string_view summary) {
  const std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (style_ == ProgressStyle::kSilent) return;
  std::string line = fmt::format("{}: done in {}", label_, format_duration(elapsed_seconds()));
  if (!summary.empty()) line += fmt::format(", {}", summary);
  if (bar_open_) line = "\r\x1b[K" + line;
  bar_open_ = false;
  line += '\n';
  std::fputs(line.c_str(), options_.out);
  std::fflush(options_.out);
}

}  // namespace auvplan
