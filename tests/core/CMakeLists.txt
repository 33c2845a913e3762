auvplan_test(core_test LABELS sanitize SOURCES rng_test.cpp atomic_file_test.cpp csv_test.cpp geo_test.cpp html_test.cpp parallel_test.cpp progress_test.cpp sha256_test.cpp DEPS auvplan_core)
