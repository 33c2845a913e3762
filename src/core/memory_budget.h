// SPDX-License-Identifier: MIT
// How much memory one run may take: large allocations (grids, frame buffers, decoded images) are
// estimated first and refused above the budget with a message naming the size, instead of running
// for minutes and ending in std::bad_alloc.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace auvplan {

/// Share of physical memory the budget is by default.
inline constexpr double kDefaultMemoryShare = 0.5;

/// Physical memory of the machine, or the cgroup's memory limit when that is lower, bytes
/// (0 when neither can be read).
std::uint64_t physical_memory_bytes();

/// The budget in force: set_memory_budget_bytes()'s value, else kDefaultMemoryShare of
/// physical_memory_bytes() (4 GiB when that is unknown).
std::uint64_t memory_budget_bytes();

/// Sets the budget for the process (the CLI's --max-memory); 0 restores the default.
void set_memory_budget_bytes(std::uint64_t bytes);

/// a × b (× c), saturating at UINT64_MAX instead of wrapping, for size estimates.
std::uint64_t saturating_product(std::uint64_t a, std::uint64_t b, std::uint64_t c = 1);

/// Throws InputError "WHERE: error: WHAT needs SIZE, more than the memory budget of BUDGET (half of
/// the machine's MEM; --max-memory sets it)" when `bytes` exceeds memory_budget_bytes().
/// `what` says what would be allocated ("a region cut of 20000 x 20000 nodes").
void require_memory(std::string_view where, std::string_view what, std::uint64_t bytes);

}  // namespace auvplan
