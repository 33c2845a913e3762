// SPDX-License-Identifier: MIT
#include "core/memory_budget.h"

#include <unistd.h>

#include <fmt/format.h>

#include <atomic>
#include <fstream>
#include <limits>

#include "core/error.h"
#include "core/text.h"

namespace auvplan {
namespace {

std::atomic<std::uint64_t> g_budget{0};

// cgroup v2 (memory.max) or v1 (memory.limit_in_bytes) limit of this process, 0 when none.
std::uint64_t cgroup_limit() {
  for (const char* file :
       {"/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory/memory.limit_in_bytes"}) {
    std::ifstream in(file);
    std::string text;
    if (!(in >> text) || text == "max") continue;
    try {
      return std::stoull(text);
    } catch (const std::exception&) {
      continue;
    }
  }
  return 0;
}

}  // namespace

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGESIZE);
  std::uint64_t mem = pages > 0 && page > 0 ? saturating_product(static_cast<std::uint64_t>(pages),
                                                                 static_cast<std::uint64_t>(page))
                                            : 0;
  const std::uint64_t limit = cgroup_limit();
  if (limit > 0 && (mem == 0 || limit < mem)) mem = limit;
  return mem;
}

std::uint64_t memory_budget_bytes() {
  const std::uint64_t set = g_budget.load();
  if (set > 0) return set;
  const std::uint64_t mem = physical_memory_bytes();
  return mem > 0 ? static_cast<std::uint64_t>(static_cast<double>(mem) * kDefaultMemoryShare)
                 : std::uint64_t{4} << 30;
}

void set_memory_budget_bytes(std::uint64_t bytes) { g_budget.store(bytes); }

std::uint64_t saturating_product(std::uint64_t a, std::uint64_t b, std::uint64_t c) {
  constexpr auto kMax = std::numeric_limits<std::uint64_t>::max();
  auto mul = [](std::uint64_t x, std::uint64_t y) {
    return (x != 0 && y > kMax / x) ? kMax : x * y;
  };
  return mul(mul(a, b), c);
}

void require_memory(std::string_view where, std::string_view what, std::uint64_t bytes) {
  const std::uint64_t budget = memory_budget_bytes();
  if (bytes <= budget) return;
  const std::string source = g_budget.load() > 0
                                 ? "set by --max-memory"
                                 : fmt::format("half of the machine's {}; --max-memory sets it",
                                               fmt_byte_size(physical_memory_bytes()));
  throw InputError(fmt::format("{}: error: {} needs {}, more than the memory budget of {} ({})",
                               where, what, fmt_byte_size(bytes), fmt_byte_size(budget), source));
}

}  // namespace auvplan
