# Compile settings shared by every auvplan target (never applied to third-party code).

# One set of floating-point flags everywhere: no -march=native, no FMA contraction, so a seed gives
# the same numbers on every x86-64 machine (see docs/algorithms.md, "Determinism").
set(AUVPLAN_FP_FLAGS -ffp-contract=off -fno-fast-math)

function(auvplan_target_defaults target)
  target_compile_options(${target} PRIVATE
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion ${AUVPLAN_FP_FLAGS})
  if(AUVPLAN_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(AUVPLAN_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# auvplan_module(NAME SOURCES... [DEPS libs...] [PRIVATE_DEPS libs...])
# Declares library auvplan_<NAME>; include paths are rooted at src/ ("core/rng.h").
function(auvplan_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(auvplan_${name} STATIC ${ARG_SOURCES})
  target_include_directories(auvplan_${name} PUBLIC "${PROJECT_SOURCE_DIR}/src")
  target_link_libraries(auvplan_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  auvplan_target_defaults(auvplan_${name})
endfunction()

# auvplan_test(NAME SOURCES... DEPS libs...): one GoogleTest executable per module, discovered by ctest.
# Tests run with the repository root as working directory and AUVPLAN_SOURCE_DIR defined.
function(auvplan_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             AUVPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  auvplan_target_defaults(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${ARG_LABELS}")
endfunction()
