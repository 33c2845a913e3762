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
    # -O1 as the sanitizers' docs advise: -O0 Eigen code runs the planner tests an order of
    # magnitude slower, and -O1 keeps the reports exact (asserts stay on in a Debug build).
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined -O1)
    # GCC 12 at -O1 with the sanitizers warns "may be used uninitialized" inside libstdc++'s
    # <regex> and <functional> (GCC bug 105562), not in our code; the Release build keeps the warning.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
    # PUBLIC: whatever links a sanitized static library needs the sanitizers' runtimes too (the
    # installed package's consumers included, tests/install).
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
    # Under ASan Eigen switches to its hand-made aligned allocator while Debian's libpagmo (built
    # without ASan) uses plain malloc: objects crossing the boundary are freed by the wrong one
    # ("heap-buffer-overflow in handmade_aligned_free"). Telling Eigen malloc is aligned makes
    # both sides agree (NOTES-platform.md, "Sanitizers and Debian's libpagmo").
    target_compile_definitions(${target} PRIVATE EIGEN_MALLOC_ALREADY_ALIGNED=1)
  endif()
endfunction()

# auvplan_module(NAME SOURCES... [PRIVATE_HEADERS h...] [DEPS libs...] [PRIVATE_DEPS libs...])
# Declares library auvplan_<NAME> (exported as auvplan::<NAME>). Include paths are rooted at the
# module folder's parent ("core/rng.h"), but a module sees only the public headers of the modules it
# links: every header of src/<NAME>/ not listed in PRIVATE_HEADERS is public and is linked into
# build/include/<NAME>/<NAME>/, the only folder dependents get; the module itself also sees its
# private headers. So an include that goes up a layer, or into another module's private header,
# fails to compile rather than only to link.
function(auvplan_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PRIVATE_HEADERS;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(auvplan_${name} STATIC ${ARG_SOURCES})
  set(src_dir "${PROJECT_SOURCE_DIR}/src/${name}")
  set(public_root "${PROJECT_BINARY_DIR}/include/${name}")
  set(private_root "${PROJECT_BINARY_DIR}/include-private/${name}")
  file(GLOB_RECURSE headers RELATIVE "${src_dir}" CONFIGURE_DEPENDS "${src_dir}/*.h")
  if(ARG_PRIVATE_HEADERS)
    list(REMOVE_ITEM headers ${ARG_PRIVATE_HEADERS})
  endif()
  file(REMOVE_RECURSE "${public_root}")
  foreach(h ${headers})
    get_filename_component(sub "${h}" DIRECTORY)
    file(MAKE_DIRECTORY "${public_root}/${name}/${sub}")
    file(CREATE_LINK "${src_dir}/${h}" "${public_root}/${name}/${h}" SYMBOLIC)
    install(FILES "${src_dir}/${h}" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/auvplan/${name}/${sub}")
  endforeach()
  file(MAKE_DIRECTORY "${private_root}")
  if(NOT EXISTS "${private_root}/${name}")
    file(CREATE_LINK "${src_dir}" "${private_root}/${name}" SYMBOLIC)
  endif()
  target_include_directories(auvplan_${name} PRIVATE "${private_root}")
  target_include_directories(auvplan_${name} PUBLIC
    "$<BUILD_INTERFACE:${public_root}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/auvplan>")
  target_link_libraries(auvplan_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(auvplan_${name} PROPERTIES EXPORT_NAME ${name})
  auvplan_target_defaults(auvplan_${name})
  install(TARGETS auvplan_${name} EXPORT auvplanTargets ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}")
endfunction()

# auvplan_test(NAME SOURCES... DEPS libs...): one GoogleTest executable per module, discovered by ctest.
# Tests run with the repository root as working directory and AUVPLAN_SOURCE_DIR defined.
function(auvplan_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gmock GTest::gtest_main)
  # Tests may reach into a module's private headers.
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/src")
  target_compile_definitions(${name} PRIVATE AUVPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             AUVPLAN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  auvplan_target_defaults(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}" DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${ARG_LABELS}")
endfunction()
