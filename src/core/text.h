// SPDX-License-Identifier: MIT
// Text for messages users see: a user's value shortened and made printable, byte sizes in words.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace auvplan {

/// Longest excerpt of a user's value that a message shows, bytes.
inline constexpr std::size_t kMaxShownBytes = 60;

/// `text` as it may appear inside a one-line message: control characters escaped as \xNN, and
/// cut after `max_bytes` bytes (never inside a UTF-8 sequence) with "..." appended, so a 900 KB
/// number or a 200 KB name never becomes a 900 KB message.
std::string excerpt(std::string_view text, std::size_t max_bytes = kMaxShownBytes);

/// excerpt() in single quotes: 'value' or 'valu...'.
std::string quoted_excerpt(std::string_view text, std::size_t max_bytes = kMaxShownBytes);

/// A byte count for people: "512 bytes", "1.8 MiB", "6.4 GiB" (binary units, one decimal).
std::string fmt_byte_size(std::uint64_t bytes);

}  // namespace auvplan
