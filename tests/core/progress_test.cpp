// SPDX-License-Identifier: MIT
#include "core/progress.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

namespace auvplan {
namespace {

// Captures what a Progress writes: a temporary FILE read back as a string.
class Capture {
 public:
  Capture() : file_(std::tmpfile()) {}
  ~Capture() { std::fclose(file_); }
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  std::FILE* file() { return file_; }
  std::string text() {
    std::fflush(file_);
    std::rewind(file_);
    std::string out;
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, file_)) > 0) out.append(buf, n);
    return out;
  }

 private:
  std::FILE* file_;
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      out.push_back(text.substr(start));
      break;
    }
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

TEST(FormatDuration, PicksAUnitForPeople) {
  EXPECT_EQ(format_duration(0.4213), "0.42 s");
  EXPECT_EQ(format_duration(12.34), "12.3 s");
  EXPECT_EQ(format_duration(125.0), "2 min 05 s");
  EXPECT_EQ(format_duration(3720.0), "1 h 02 min");
  EXPECT_EQ(format_duration(-3.0), "0.00 s");
}

TEST(Progress, LinesModePrintsEveryTenthAndAFinalLine) {
  Capture cap;
  double t = 0.0;
  {
    Progress p("bench", 100,
               {.style = ProgressStyle::kLines, .out = cap.file(), .clock = [&] { return t; }});
    for (int i = 0; i < 100; ++i) {
      t += 0.125;  // exact in binary, so the printed times are too
      p.advance("step");
    }
    p.finish("1440 runs");
  }
  const auto out = lines(cap.text());
  ASSERT_EQ(out.size(), 11u) << cap.text();
  EXPECT_EQ(out[0], "bench: 10/100 (10%) 1.25 s, 11.2 s left step");
  EXPECT_EQ(out[9], "bench: 100/100 (100%) 12.5 s step");
  EXPECT_EQ(out[10], "bench: done in 12.5 s, 1440 runs");
  EXPECT_EQ(cap.text().find('\r'), std::string::npos);
}

TEST(Progress, LinesModePrintsEveryStepOfShortWork) {
  Capture cap;
  Progress p("plan", 3,
             {.style = ProgressStyle::kLines, .out = cap.file(), .clock = [] { return 0.0; }});
  p.advance("amfa run 0");
  p.advance();
  p.advance("ga run 0");
  const auto out = lines(cap.text());
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0], "plan: 1/3 (33%) 0.00 s, 0.00 s left amfa run 0");
  EXPECT_EQ(out[1], "plan: 2/3 (67%) 0.00 s, 0.00 s left");  // rounded, not cut
  EXPECT_EQ(out[2], "plan: 3/3 (100%) 0.00 s ga run 0");
}

TEST(Progress, BarRedrawsInPlaceAndEndsWithTheSummaryLine) {
  Capture cap;
  double t = 0.0;
  {
    Progress p("bench", 4,
               {.style = ProgressStyle::kBar, .out = cap.file(), .clock = [&] { return t; }});
    for (int i = 0; i < 4; ++i) {
      t += 1.0;
      p.advance("sphere/small");
    }
    p.finish();
  }
  const std::string text = cap.text();
  // Four redraws, each starting with a carriage return, then the cleared final line.
  EXPECT_NE(
      text.find(
          "\rbench [######..................] 1/4  25% 1.00 s, 3.00 s left  sphere/small\x1b[K"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("\rbench [########################] 4/4 100% 4.00 s"), std::string::npos);
  EXPECT_TRUE(text.ends_with("\r\x1b[Kbench: done in 4.00 s\n")) << text;
  EXPECT_EQ(lines(text).size(), 1u);  // the bar never started a new line
}

TEST(Progress, BarIsThrottledButShowsTheLastStep) {
  Capture cap;
  Progress p("x", 1000,
             {.style = ProgressStyle::kBar, .out = cap.file(), .clock = [] { return 5.0; }});
  for (int i = 0; i < 1000; ++i) p.advance();
  const std::string text = cap.text();
  std::size_t redraws = 0;
  for (const char c : text) redraws += c == '\r' ? 1 : 0;
  EXPECT_EQ(redraws, 2u);  // the first step, and the last one despite the frozen clock
  EXPECT_NE(text.find("1000/1000"), std::string::npos);
}

TEST(Progress, BarIsCutToTheWidth) {
  Capture cap;
  Progress p("x", 2, {.style = ProgressStyle::kBar, .out = cap.file(), .width = 50, .clock = [] {
                        return 0.0;
                      }});
  p.advance(std::string(200, 'd'));
  std::string text = cap.text();
  ASSERT_TRUE(text.starts_with("\r"));
  ASSERT_TRUE(text.ends_with("\x1b[K"));
  EXPECT_EQ(text.size(), 1 + 49 + 3);
}

TEST(Progress, DestructorEndsAnOpenBarLine) {
  Capture cap;
  {
    Progress p("x", 2,
               {.style = ProgressStyle::kBar, .out = cap.file(), .clock = [] { return 0.0; }});
    p.advance();
  }
  EXPECT_TRUE(cap.text().ends_with("\n"));
}

TEST(Progress, SilentWritesNothingAndStepsAreClamped) {
  Capture cap;
  Progress p("x", 2, {.style = ProgressStyle::kSilent, .out = cap.file()});
  p.advance({}, 5);
  p.finish("done");
  EXPECT_EQ(p.done(), 2u);
  EXPECT_EQ(cap.text(), "");
}

TEST(Progress, AutoIsLinesForAFile) {
  Capture cap;
  const Progress p("x", 1, {.out = cap.file()});
  EXPECT_EQ(p.style(), ProgressStyle::kLines);
  EXPECT_FALSE(is_terminal(cap.file()));
}

TEST(Progress, AdvanceIsSafeFromManyThreads) {
  Capture cap;
  Progress p("x", 4000, {.style = ProgressStyle::kLines, .out = cap.file()});
  std::vector<std::thread> workers;
  for (int w = 0; w < 4; ++w) {
    workers.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) p.advance();
    });
  }
  for (auto& w : workers) w.join();
  EXPECT_EQ(p.done(), 4000u);
  EXPECT_EQ(lines(cap.text()).size(), 10u);
}

TEST(Progress, FinishTwiceAndAdvanceAfterFinishDoNothing) {
  Capture cap;
  Progress p("x", 2,
             {.style = ProgressStyle::kLines, .out = cap.file(), .clock = [] { return 0.0; }});
  p.finish();
  p.finish();
  p.advance();
  EXPECT_EQ(cap.text(), "x: done in 0.00 s\n");
}

TEST(Progress, PercentIsRoundedAndTimeLeftExtrapolates) {
  Capture cap;
  double t = 0.0;
  {
    Progress p("plan", 6,
               {.style = ProgressStyle::kLines, .out = cap.file(), .clock = [&] { return t; }});
    t = 2.0;
    p.advance();  // 1/6 is 16.7 %: shown as 17 %, with 5 more steps of 2 s to go
    t = 11.5;
    for (int i = 0; i < 5; ++i) p.advance();
  }
  const auto out = lines(cap.text());
  ASSERT_GE(out.size(), 2u) << cap.text();
  EXPECT_EQ(out[0], "plan: 1/6 (17%) 2.00 s, 10.0 s left");
  EXPECT_EQ(out[1], "plan: 2/6 (33%) 11.5 s, 23.0 s left");
  EXPECT_EQ(out.back(), "plan: 6/6 (100%) 11.5 s");
}

}  // namespace
}  // namespace auvplan
