# Statistics for comparing planners over many runs: rank tests, multiple-comparison correction,
# effect sizes, Friedman ranks, performance profiles and ECDFs. Pure functions of numbers; core only.
auvplan_module(stats
  SOURCES descriptive.cpp distributions.cpp friedman.cpp profiles.cpp rank_tests.cpp
  DEPS auvplan_core
  PRIVATE_DEPS fmt::fmt)
