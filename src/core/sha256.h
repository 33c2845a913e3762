// SPDX-License-Identifier: MIT
// SHA-256 (FIPS 180-4) for provenance and reuse keys: result files record the digest of the
// scenario they came from.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace auvplan {

/// Incremental SHA-256. Not for secrets (no side-channel care), only for identifying files.
class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  /// The digest as 64 lowercase hex digits; the object must not be updated afterwards.
  std::string hex_digest();

 private:
  void block(const unsigned char* p);

  std::array<std::uint32_t, 8> state_;
  std::array<unsigned char, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t total_bytes_ = 0;
};

/// SHA-256 of `bytes` as 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);
/// SHA-256 of a file's content. Throws InputError ("PATH: cannot read: REASON").
std::string sha256_file(const std::filesystem::path& path);

}  // namespace auvplan
