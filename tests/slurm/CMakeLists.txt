# A single-node Slurm cluster started on this machine runs a small sweep as a job array and a
# dependent merge (scripts/slurm/); the merged folder must equal a single-process sweep's. The
# script fails, never skips, when slurm-wlm or munge is missing (scripts/setup.sh installs them).
add_test(NAME slurm_sweep
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh" "$<TARGET_FILE:auvplan>"
          "${PROJECT_SOURCE_DIR}")
set_tests_properties(slurm_sweep PROPERTIES LABELS slurm TIMEOUT 300)
