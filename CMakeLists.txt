cmake_minimum_required(VERSION 3.20)
project(auvplan VERSION 0.1.0 DESCRIPTION "3D AUV path planning with the modified firefly algorithm" LANGUAGES CXX)

option(AUVPLAN_WERROR "Treat compiler warnings as errors on auvplan targets" OFF)
option(AUVPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUVPLAN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(AUVPLAN_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(AUVPLAN_FUZZ "Build libFuzzer targets (needs clang)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(AuvplanTargets)

# Third-party packages, all from Debian 12 (scripts/setup.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(GDAL CONFIG REQUIRED)
find_package(PROJ CONFIG REQUIRED)  # the planning frame and geodesics (core); GDAL depends on it too
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)
find_path(PCG_INCLUDE_DIR pcg_random.hpp)
set(AUVPLAN_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf" CACHE FILEPATH "TrueType font for figure text")
set(AUVPLAN_ETOPO5_FILE "/usr/share/ferret-vis/data/etopo5.cdf" CACHE FILEPATH "ETOPO5 netCDF from Debian's ferret-datasets")

if(AUVPLAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  enable_testing()
endif()

add_subdirectory(src)
if(AUVPLAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(AUVPLAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()

# `cmake --install`: the auvplan binary, every module library with its public headers
# (include/auvplan/<module>/), and a CMake package: find_package(auvplan) → auvplan::<module>.
include(CMakePackageConfigHelpers)
install(EXPORT auvplanTargets NAMESPACE auvplan:: DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/auvplan")
configure_package_config_file(cmake/auvplanConfig.cmake.in
  "${PROJECT_BINARY_DIR}/auvplanConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/auvplan")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/auvplanConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/auvplanConfig.cmake"
              "${PROJECT_BINARY_DIR}/auvplanConfigVersion.cmake"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/auvplan")
