// SPDX-License-Identifier: MIT
// The cases of issue 16 ("nothing lost, nothing half-written, no crash"), end to end: each failed
// before the output-folder transaction, the bounded readers and the grid checks.
#include <fcntl.h>
#include <gdal_priv.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "run_cli.h"

namespace auvplan::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Every regular file under `root`, relative path -> bytes.
std::map<std::string, std::string> files_under(const fs::path& root) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  if (!fs::exists(root, ec)) return out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file())
      out[e.path().lexically_relative(root).generic_string()] = slurp(e.path());
  }
  return out;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Starts `auvplan ARGS...` without waiting (stdout and stderr to files in `dir`).
pid_t spawn_auvplan(const std::vector<std::string>& args, const fs::path& dir) {
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  const int out = ::open((dir / "child.out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int err = ::open((dir / "child.err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(out, 1);
  ::dup2(err, 2);
  if (::chdir(AUVPLAN_SOURCE_DIR) != 0) ::_exit(127);
  std::vector<std::string> copy = args;
  std::string binary = AUVPLAN_BINARY_DIR "/src/cli/auvplan";
  std::vector<char*> argv{binary.data()};
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(binary.c_str(), argv.data());
  ::_exit(127);
}

// Files in the staging folders beside `target` (what a running writer has written so far).
// Counts while the writer works: the staging folder can be renamed away mid-walk, so every step
// takes an error_code (a range-for's increment would throw) and a vanished folder ends the count.
std::size_t staged_files(const fs::path& target) {
  std::size_t n = 0;
  std::error_code ec;
  const std::string prefix = fmt::format(".{}.auvplan-staging-", target.filename().string());
  for (fs::directory_iterator e(target.parent_path(), ec), end; !ec && e != end; e.increment(ec)) {
    if (e->path().filename().string().rfind(prefix, 0) != 0) continue;
    std::error_code walk;
    for (fs::recursive_directory_iterator f(e->path(), walk), stop; !walk && f != stop;
         f.increment(walk)) {
      std::error_code type;
      n += f->is_regular_file(type) && f->path().filename() != ".auvplan-manifest";
    }
  }
  return n;
}

std::vector<std::string> plan_args(const fs::path& out, const std::string& algorithm, int runs) {
  return {"plan",
          "scenarios/tiny-ridge.yaml",
          "-o",
          out.string(),
          "--no-figures",
          "--threads",
          "1",
          "--algorithm",
          algorithm,
          "--runs",
          std::to_string(runs),
          "--evaluations",
          "300"};
}

// ---- data loss ---------------------------------------------------------------------------------

TEST(Hardening, PlanKeepsWhatTheUserPutInItsFolder) {
  const fs::path base = make_temp_dir("harden-keep");
  const fs::path out = base / "out";
  ASSERT_LE(run_auvplan(plan_args(out, "amfa", 2)).exit_code, 1);
  put(out / "runs/survey-2024/notes.txt", "survey notes");
  put(out / "notes.txt", "mine");
  const auto second = run_auvplan(plan_args(out, "pso", 1));
  ASSERT_LE(second.exit_code, 1) << second.err;
  EXPECT_EQ(slurp(out / "runs/survey-2024/notes.txt"), "survey notes");
  EXPECT_EQ(slurp(out / "notes.txt"), "mine");
  EXPECT_EQ(names_in(out / "runs"), (std::vector<std::string>{"pso-000", "survey-2024"}));
  EXPECT_EQ(names_in(base), std::vector<std::string>{"out"});  // no lock, no staging left
  fs::remove_all(base);
}

TEST(Hardening, AnInvalidStartRemovesNoFileItDidNotWrite) {
  const fs::path base = make_temp_dir("harden-invalid");
  const fs::path out = base / "out";
  put(out / "metrics.md", "my metrics");
  put(out / "path.csv", "my path");
  const std::string yaml = slurp("scenarios/tiny-ridge.yaml");
  std::string bad = yaml;
  bad.replace(bad.find("start: {lon_deg: 0.005, lat_deg: 0.025, depth_m: 600}"),
              std::string("start: {lon_deg: 0.005, lat_deg: 0.025, depth_m: 600}").size(),
              "start: {lon_deg: 0.025, lat_deg: 0.025, depth_m: 900}");  // inside the ridge
  put(base / "invalid.yaml", bad);
  const auto r =
      run_auvplan({"plan", (base / "invalid.yaml").string(), "-o", out.string(), "--no-figures"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(slurp(out / "metrics.md"), "my metrics");
  EXPECT_EQ(slurp(out / "path.csv"), "my path");
  EXPECT_TRUE(fs::exists(out / "result.json"));
  fs::remove_all(base);
}

// ---- half-written folders ----------------------------------------------------------------------

// kill -9 at growing points of the writing (and before it): the folder is wholly the old plan's
// or wholly the new one's, never a mix; the next run leaves nothing beside it.
TEST(Hardening, APlanKilledWhileWritingLeavesTheOldFolderOrTheNew) {
  const fs::path base = make_temp_dir("harden-kill");
  const fs::path out = base / "out";
  ASSERT_LE(run_auvplan(plan_args(out, "pso", 3)).exit_code, 1);
  auto old_files = files_under(out);
  ASSERT_TRUE(old_files.count("runs/pso-002/path.csv"));
  int saw_old = 0, saw_new = 0;
  for (const std::size_t after : {std::size_t{0}, std::size_t{5}, std::size_t{40}}) {
    const pid_t child = spawn_auvplan(plan_args(out, "amfa", 30), base);
    ASSERT_GT(child, 0);
    int status = 0;
    // Waits for the writer to reach `after` staged files (or to finish), then kills it.
    while (::waitpid(child, &status, WNOHANG) == 0) {
      if (staged_files(out) > after) {
        ::kill(child, SIGKILL);
        ::waitpid(child, &status, 0);
        break;
      }
      std::this_thread::yield();
    }
    const auto now = files_under(out);
    if (now == old_files) {
      ++saw_old;
    } else {
      ++saw_new;
      // Wholly new: every run of the new plan and nothing of the old one.
      for (int r = 0; r < 30; ++r) {
        EXPECT_TRUE(now.count(fmt::format("runs/amfa-{:03d}/trace.csv", r))) << r;
      }
      for (const auto& [name, bytes] : now) EXPECT_EQ(name.find("pso-"), std::string::npos);
      EXPECT_THAT(now.at("result.json"), HasSubstr("\"amfa\""));
    }
    // The next writer cleans up after the killed one (and makes the old state of the next round).
    ASSERT_LE(run_auvplan(plan_args(out, "pso", 3)).exit_code, 1);
    EXPECT_EQ(names_in(base), (std::vector<std::string>{"child.err", "child.out", "out"}));
    old_files = files_under(out);
  }
  EXPECT_EQ(saw_old + saw_new, 3);
  fs::remove_all(base);
}

// A full disk (a 2 MiB tmpfs, room for one small plan but not for a second beside it; needs root):
// "could not write" has its own status and message, and the earlier result folder is left whole.
TEST(Hardening, AFullDiskExitsThreeAndLeavesTheOldFolder) {
  const fs::path base = make_temp_dir("harden-full");
  const fs::path mnt = base / "tmpfs";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=2m") != 0) {
    fs::remove_all(base);
    GTEST_SKIP() << "cannot mount a tmpfs (not root?)";
  }
  const fs::path out = mnt / "out";
  ASSERT_LE(run_auvplan(plan_args(out, "pso", 1)).exit_code, 1);
  const auto before = files_under(out);
  const auto r = run_auvplan(plan_args(out, "amfa", 60));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("error: cannot write: No space left on device"));
  EXPECT_THAT(r.err, Not(HasSubstr("auvplan-staging")));  // names the user's folder
  EXPECT_EQ(files_under(out), before);
  EXPECT_EQ(names_in(mnt), std::vector<std::string>{"out"});
  ::umount2(mnt.c_str(), MNT_DETACH);
  fs::remove_all(base);
}

// A late input error (a second scenario's seabed cannot be read) used to leave the first
// scenario's results written and exit 2 ("bad input, nothing written").
TEST(Hardening, ReportWithALateInputErrorWritesNothing) {
  const fs::path base = make_temp_dir("harden-report");
  std::string yaml = slurp("tests/data/scenarios/valid/file-source.yaml");
  // The grid covers lon 111-113, lat 15.5-17.5: a region beyond it fails when the grid is cut.
  yaml.replace(yaml.find("lon_max_deg: 113.0"), std::string("lon_max_deg: 113.0").size(),
               "lon_max_deg: 114.5");
  put(base / "late.yaml", yaml);
  fs::copy(AUVPLAN_SOURCE_DIR "/tests/data/scenarios/valid/grids", base / "grids");
  const auto r = run_auvplan({"report", "scenarios/tiny-ridge.yaml", (base / "late.yaml").string(),
                              "-o", (base / "report").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("not inside the raster's coverage"));
  EXPECT_FALSE(fs::exists(base / "report"));
  fs::remove_all(base);
}

// ---- concurrent writers
// --------------------------------------------------------------------------

TEST(Hardening, ASecondWriterIsTurnedAwayAndToldWhoHoldsTheFolder) {
  const fs::path base = make_temp_dir("harden-two");
  const fs::path out = base / "out";
  const pid_t first = spawn_auvplan(plan_args(out, "amfa", 200), base);
  // The first writer holds the lock once its lock file exists.
  while (!fs::exists(base / ".out.auvplan-lock")) {
    int status = 0;
    ASSERT_EQ(::waitpid(first, &status, WNOHANG), 0) << slurp(base / "child.err");
    std::this_thread::yield();
  }
  const auto second = run_auvplan(plan_args(out, "pso", 1));
  EXPECT_EQ(second.exit_code, 3);
  EXPECT_THAT(second.err, HasSubstr(out.string() + ": error: cannot write: auvplan (pid " +
                                    std::to_string(first) + ", since "));
  EXPECT_THAT(second.err, HasSubstr("auvplan plan scenarios/tiny-ridge.yaml -o " + out.string()));
  int status = 0;
  ::waitpid(first, &status, 0);
  EXPECT_LE(WEXITSTATUS(status), 1);
  // The first writer's plan, whole.
  EXPECT_TRUE(fs::exists(out / "runs/amfa-199/trace.csv"));
  EXPECT_FALSE(fs::exists(out / "runs/pso-000"));
  fs::remove_all(base);
}

// ---- crash, hang
// -----------------------------------------------------------------------------------

TEST(Hardening, CompareOfADeeplyNestedResultIsALocatedError) {
  const fs::path base = make_temp_dir("harden-deep");
  fs::copy(AUVPLAN_SOURCE_DIR "/tests/data/compare/golden/tiny", base / "golden");
  fs::copy(AUVPLAN_SOURCE_DIR "/tests/data/compare/golden/tiny", base / "new");
  put(base / "new/result.json",
      "{\"a\": " + std::string(70000, '[') + std::string(70000, ']') + "}");
  const auto r = run_auvplan({"compare", (base / "golden").string(), (base / "new").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr((base / "new/result.json").string() +
                               ":1:70: error: nested deeper than 64 levels"));
  fs::remove_all(base);
}

TEST(Hardening, CheckOfAFifoFailsAtOnce) {
  const fs::path base = make_temp_dir("harden-fifo");
  ASSERT_EQ(::mkfifo((base / "s.yaml").c_str(), 0600), 0);
  const auto r = run_auvplan({"check", (base / "s.yaml").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, (base / "s.yaml").string() + ": error: cannot read: not a regular file\n");
  fs::remove_all(base);
}

// ---- silent corruption, memory
// ---------------------------------------------------------------------

// file-source.yaml (lon 111-113, lat 15.5-17, start and goal 100 m deep) over `file`, elevations.
std::string grid_yaml(const std::string& file) {
  std::string yaml = slurp("tests/data/scenarios/valid/file-source.yaml");
  yaml.replace(yaml.find("path: grids/tiny.asc"), std::string("path: grids/tiny.asc").size(),
               "path: " + file);
  yaml.replace(yaml.find("sign: depth"), std::string("sign: depth").size(), "sign: elevation");
  return yaml;
}

// A scenario over a grid file written by GDAL (`driver`), its values from `value`.
void write_grid_scenario(const fs::path& dir, const char* driver, const std::string& file,
                         int width, int height, double (*value)(int, int), const char** options,
                         bool write_values = true) {
  GDALAllRegister();
  GDALDriver* mem =
      GetGDALDriverManager()->GetDriverByName(std::string(driver) == "netCDF" ? "MEM" : driver);
  GDALDataset* ds = mem->Create(std::string(driver) == "netCDF" ? "" : (dir / file).c_str(), width,
                                height, 1, GDT_Float32, const_cast<char**>(options));
  double gt[6] = {111.0, 2.0 / width, 0.0, 17.5, 0.0, -2.0 / height};
  ds->SetGeoTransform(gt);
  if (write_values) {
    std::vector<float> row(static_cast<std::size_t>(width));
    for (int j = 0; j < height; ++j) {
      for (int i = 0; i < width; ++i)
        row[static_cast<std::size_t>(i)] = static_cast<float>(value(i, j));
      ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, j, width, 1, row.data(), width, 1,
                                               GDT_Float32, 0, 0, nullptr),
                CE_None);
    }
  }
  if (std::string(driver) == "netCDF") {
    GDALDataset* nc = GetGDALDriverManager()->GetDriverByName("netCDF")->CreateCopy(
        (dir / file).c_str(), ds, FALSE, nullptr, nullptr, nullptr);
    GDALClose(nc);
  }
  GDALClose(ds);
  put(dir / "s.yaml", grid_yaml(file));
}

double deep(int, int) { return -1500.0; }
double absurd(int i, int j) { return i == 5 && j == 7 ? -3.4e38 : -1500.0; }

TEST(Hardening, ATruncatedNetcdfIsRejectedNotPlannedOver) {
  const fs::path base = make_temp_dir("harden-nc");
  write_grid_scenario(base, "netCDF", "g.nc", 56, 36, deep, nullptr);
  const std::string bytes = slurp(base / "g.nc");
  put(base / "g.nc", bytes.substr(0, 4000));
  const auto r = run_auvplan({"plan", (base / "s.yaml").string(), "-o", (base / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr((base / "g.nc").string() + ": error: the file is truncated (4000 "
                                                          "bytes; its netCDF header describes"));
  EXPECT_THAT(r.err, HasSubstr("has no values from lon "));
  EXPECT_FALSE(fs::exists(base / "out"));
  fs::remove_all(base);
}

TEST(Hardening, AbsurdElevationsAreRejectedNotFeasible) {
  const fs::path base = make_temp_dir("harden-absurd");
  write_grid_scenario(base, "GTiff", "g.tif", 20, 20, absurd, nullptr);
  const auto r = run_auvplan({"plan", (base / "s.yaml").string(), "-o", (base / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(": error: elevation -3.4e+38 m at lon 111.55, lat 16.75 is outside "
                               "the physical range -12000 to 12000 m"));
  fs::remove_all(base);
}

TEST(Hardening, AHugeSparseTiffIsRefusedAtOnceNamingTheSize) {
  const fs::path base = make_temp_dir("harden-sparse");
  const char* options[] = {"TILED=YES", "SPARSE_OK=TRUE", nullptr};
  write_grid_scenario(base, "GTiff", "big.tif", 20000, 20000, deep, options, false);
  EXPECT_LT(fs::file_size(base / "big.tif"), 2u << 20);
  const auto r = run_auvplan(
      {"plan", (base / "s.yaml").string(), "-o", (base / "out").string(), "--max-memory", "4G"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("nodes needs "));
  EXPECT_THAT(r.err, HasSubstr("more than the memory budget of 4.0 GiB (set by --max-memory)"));
  EXPECT_THAT(r.err, Not(HasSubstr("bad_alloc")));
  fs::remove_all(base);
}

TEST(Hardening, APngBombIsRefusedByCompareFromItsHeader) {
  const fs::path base = make_temp_dir("harden-bomb");
  fs::copy(AUVPLAN_SOURCE_DIR "/tests/data/compare/golden/tiny", base / "golden");
  fs::copy(AUVPLAN_SOURCE_DIR "/tests/data/compare/golden/tiny", base / "new");
  fs::copy_file(AUVPLAN_SOURCE_DIR "/tests/fuzz/corpus-png/bomb-40000x40000.png",
                base / "new/plot.png", fs::copy_options::overwrite_existing);
  const auto r = run_auvplan(
      {"compare", (base / "golden").string(), (base / "new").string(), "--max-memory", "1G"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr((base / "new/plot.png").string() +
                               ": error: decoding a PNG of 40000 x 40000 pixels needs "));
  EXPECT_THAT(r.err, Not(HasSubstr("bad_alloc")));
  fs::remove_all(base);
}

// ---- stale reuse
// -------------------------------------------------------------------------------------

// The same path, size and time but other cells: the report plans again.
TEST(Hardening, ReportReusesAFolderOnlyForTheSameSeabedCells) {
  const fs::path base = make_temp_dir("harden-reuse");
  std::string grid = "ncols 8\nnrows 6\nxllcorner 110.9\nyllcorner 15.3\ncellsize 0.3\n";
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < 8; ++i) grid += fmt::format("{}{}", i ? " " : "", -1500 - 10 * i - j);
    grid += "\n";
  }
  put(base / "g.asc", grid);
  put(base / "s.yaml", grid_yaml("g.asc") +
                           "path:\n  route_points: 4\nplanner:\n  algorithms: [amfa]\n"
                           "  population: 8\n  evaluations: 200\n  runs: 1\nrender:\n"
                           "  width_px: 400\n  height_px: 300\n");
  const std::vector<std::string> args = {"report", (base / "s.yaml").string(), "-o",
                                         (base / "report").string()};
  const auto first = run_auvplan(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_THAT(run_auvplan(args).out, HasSubstr("reused"));
  // Same length and time, one depth changed (-1500 becomes -1400).
  const fs::path file = base / "g.asc";
  const auto mtime = fs::last_write_time(file);
  std::string text = slurp(file);
  text[text.find("-1500") + 2] = '4';
  put(file, text);
  fs::last_write_time(file, mtime);
  const auto changed = run_auvplan(args);
  EXPECT_EQ(changed.exit_code, 0) << changed.err;
  EXPECT_THAT(changed.out, HasSubstr("computed"));
  EXPECT_THAT(changed.out, HasSubstr("inputs changed (settings)"));
  fs::remove_all(base);
}

// ---- the command line obeys the loader's limits
// -------------------------------------------------------

TEST(Hardening, OverridesOutsideTheLoadersRangesAreRejected) {
  const auto time = run_auvplan({"plan", "scenarios/tiny-ridge.yaml", "--ompl-time", "1e300",
                                 "--algorithm", "ompl-rrtconnect"});
  EXPECT_EQ(time.exit_code, 2);
  EXPECT_EQ(time.err,
            "auvplan plan: --ompl-time: expected a number in (0, 1000000] "
            "(planner.ompl.time_limit_s), got 1e+300\n");
  const auto evals =
      run_auvplan({"plan", "scenarios/tiny-ridge.yaml", "--evaluations", "20000000000"});
  EXPECT_EQ(evals.exit_code, 2);
  EXPECT_EQ(evals.err,
            "auvplan plan: --evaluations: expected an integer in [12, 10000000000] "
            "(planner.evaluations), got 20000000000\n");
}

// ---- messages
// --------------------------------------------------------------------------------------

TEST(Hardening, HugeValuesAreEchoedShortened) {
  // (One argument may hold at most 128 KiB: execve's limit.)
  const auto r =
      run_auvplan({"plan", "scenarios/tiny-ridge.yaml", "--seed", std::string(100000, '9')});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_LT(r.err.size(), 300u);
  EXPECT_THAT(r.err, HasSubstr("--seed: expected a non-negative integer, got '999"));
  EXPECT_THAT(r.err, HasSubstr("...'"));
  const auto option = run_auvplan({"plan", "--" + std::string(120000, 'x')});
  EXPECT_EQ(option.exit_code, 2);
  EXPECT_LT(option.err.size(), 300u);
}

// A 200 KB scenario name: a short folder name, short progress lines, no "File name too long".
TEST(Hardening, AHugeScenarioNameGivesAShortFolderAndShortLines) {
  const fs::path base = make_temp_dir("harden-name");
  std::string yaml = slurp("scenarios/tiny-ridge.yaml");
  yaml.replace(yaml.find("name: tiny-ridge"), std::string("name: tiny-ridge").size(),
               "name: " + std::string(200000, 'n'));
  put(base / "s.yaml", yaml);
  const auto r = run_auvplan({"plan", (base / "s.yaml").string(), "-o", (base / "out").string(),
                              "--no-figures", "--evaluations", "300"});
  EXPECT_LE(r.exit_code, 1) << r.err.substr(0, 500);
  EXPECT_LT(r.err.size(), 2000u);
  const auto folder = run_auvplan(
      {"report", (base / "s.yaml").string(), "-o", (base / "report").string(), "--runs", "1"});
  EXPECT_LE(folder.exit_code, 1) << folder.err.substr(0, 500);
  std::size_t longest = 0;
  for (const auto& e : fs::directory_iterator(base / "report")) {
    longest = std::max(longest, e.path().filename().string().size());
  }
  EXPECT_EQ(longest, 100u);
  fs::remove_all(base);
}

TEST(Hardening, GdalWarningsAreTheToolsOwnLines) {
  const fs::path base = make_temp_dir("harden-warn");
  write_grid_scenario(base, "GTiff", "g.tif", 20, 20, deep, nullptr);
  // PhotometricInterpretation (262) renumbered to an unknown tag: libtiff warns, reads all the
  // same.
  std::string tif = slurp(base / "g.tif");
  const auto u16 = [&tif](std::size_t at) {
    return unsigned(static_cast<unsigned char>(tif[at])) |
           unsigned(static_cast<unsigned char>(tif[at + 1])) << 8;
  };
  const std::size_t ifd = u16(4) | std::size_t{u16(6)} << 16;
  for (unsigned i = 0; i < u16(ifd); ++i) {
    const std::size_t entry = ifd + 2 + 12 * i;
    if (u16(entry) == 262)
      tif[entry] = static_cast<char>(0xe8), tif[entry + 1] = static_cast<char>(0xfd);
  }
  put(base / "g.tif", tif);
  const auto r = run_auvplan({"check", (base / "s.yaml").string()});
  EXPECT_EQ(r.exit_code, 0);
  const auto p = run_auvplan({"plan", (base / "s.yaml").string(), "-o", (base / "out").string(),
                              "--no-figures", "--evaluations", "300"});
  EXPECT_LE(p.exit_code, 1) << p.err;
  EXPECT_THAT(p.err, HasSubstr((base / "g.tif").string() +
                               ": warning: GDAL: TIFFReadDirectoryCheckOrder:"));
  EXPECT_THAT(p.err, Not(HasSubstr("Warning 1:")));  // GDAL's own stderr printer
  fs::remove_all(base);
}

}  // namespace
}  // namespace auvplan::testing
