auvplan_test(stats_test LABELS sanitize
  SOURCES descriptive_test.cpp distributions_test.cpp friedman_test.cpp profiles_test.cpp
          rank_tests_test.cpp
  DEPS auvplan_stats)
