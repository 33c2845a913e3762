auvplan_test(core_test LABELS sanitize SOURCES rng_test.cpp atomic_file_test.cpp parallel_test.cpp geo_test.cpp progress_test.cpp DEPS auvplan_core)
