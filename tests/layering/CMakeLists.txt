# The layering is enforced by the compiler, not only the linker: a translation unit of a module sees
# only the public headers of the modules it links. Each probe is built on its own by a test (they
# are not part of `all`); the upward and private ones must fail to compile, the control must not.
add_library(layering_probe_ok OBJECT EXCLUDE_FROM_ALL ok_probe.cpp)
target_link_libraries(layering_probe_ok PRIVATE auvplan_planning)
add_library(layering_probe_upward OBJECT EXCLUDE_FROM_ALL upward_probe.cpp)
target_link_libraries(layering_probe_upward PRIVATE auvplan_planning)
add_library(layering_probe_private OBJECT EXCLUDE_FROM_ALL private_probe.cpp)
target_link_libraries(layering_probe_private PRIVATE auvplan_figures)

foreach(probe ok upward private)
  add_test(NAME layering_probe_${probe}
           COMMAND "${CMAKE_COMMAND}" --build "${PROJECT_BINARY_DIR}" --target layering_probe_${probe})
  set_tests_properties(layering_probe_${probe} PROPERTIES LABELS layering RUN_SERIAL TRUE)
endforeach()
# Failing for the right reason: the header is not found (not some other compile error).
set_tests_properties(layering_probe_upward PROPERTIES
  PASS_REGULAR_EXPRESSION "upward_probe.cpp:[0-9]+:[0-9]+: fatal error: app/run_plan.h: No such file")
set_tests_properties(layering_probe_private PROPERTIES
  PASS_REGULAR_EXPRESSION "private_probe.cpp:[0-9]+:[0-9]+: fatal error: results/algorithm_json.h: No such file")

# An installed tree is usable from another project: find_package(auvplan) → auvplan::app.
add_test(NAME install_consumer
         COMMAND "${PROJECT_SOURCE_DIR}/tests/install/run_consumer.sh" "${PROJECT_BINARY_DIR}"
                 "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/scenarios/tiny-ridge.yaml")
set_tests_properties(install_consumer PROPERTIES LABELS install RUN_SERIAL TRUE TIMEOUT 900)
