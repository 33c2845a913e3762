// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <string_view>

#include "core/rng.h"

namespace auvplan::optim {

/// FNV-1a 64-bit hash of `text`: a stable (compiler- and library-independent) key for seeds.
constexpr std::uint64_t stable_hash(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

/// Seed of item `index` of the stream named `key` under `base_seed`: derive_seed(base_seed ^
/// stable_hash(key), index). Naming streams by a stable key (e.g. "sphere/small") rather than by a
/// position in a list keeps a result the same whatever else was selected in the same experiment.
constexpr std::uint64_t stream_seed(std::uint64_t base_seed, std::string_view key,
                                    std::uint64_t index) {
  return derive_seed(base_seed ^ stable_hash(key), index);
}

}  // namespace auvplan::optim
