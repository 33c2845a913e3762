// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "render/types.h"

namespace auvplan::render {

/// An 8-bit RGB image, rows top to bottom (top-left origin), 3 bytes per pixel, no row padding.
class Image {
 public:
  Image() = default;
  /// A width × height image filled with `fill`. Throws std::invalid_argument for negative sizes.
  Image(int width, int height, Color fill = colors::kWhite);

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }
  /// All pixels, row-major, RGB.
  std::span<const std::uint8_t> pixels() const { return pixels_; }
  std::span<std::uint8_t> pixels() { return pixels_; }

  /// Pointer to pixel (x, y); no bounds check beyond an assert.
  const std::uint8_t* at(int x, int y) const;
  std::uint8_t* at(int x, int y);
  /// Pixel (x, y) as an opaque Color (channels v/255).
  Color color_at(int x, int y) const;
  void set(int x, int y, Color c);

  friend bool operator==(const Image&, const Image&) = default;

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> pixels_{};
};

/// One tEXt chunk of a PNG: Latin-1 keyword (1–79 bytes, no NUL) and text.
using PngText = std::pair<std::string, std::string>;

/// Options for PNG encoding.
struct PngOptions {
  /// zlib level 1–9 of stb_image_write; 5 is ~15 % faster than stb's default 8 for a few % more
  /// bytes (measured by benchmarks/render_bench.cpp, BM_EncodePng).
  int compression_level = 5;
  /// tEXt chunks (provenance: tool version, command, scenario hash …), inserted after IHDR in
  /// order.
  std::vector<PngText> text{};

  /// Throws std::invalid_argument naming the field ("png.compression_level must be in [1, 9], got
  /// 0").
  void validate() const;
};

/// Encodes `image` as an 8-bit RGB PNG with the given tEXt chunks. Deterministic: same image and
/// options give the same bytes. Throws std::invalid_argument for an empty image or a bad keyword.
std::vector<std::uint8_t> encode_png(const Image& image, const PngOptions& options = {});

/// Encodes and writes the PNG atomically (core/atomic_file.h). Throws std::runtime_error naming the
/// path when the file cannot be written.
void write_png(const std::filesystem::path& path, const Image& image,
               const PngOptions& options = {});

/// Bytes that decoding this PNG takes at its peak, from its IHDR chunk (width, height, bit depth,
/// colour type), without decoding it. Throws InputError when the data do not start with a PNG
/// signature and an IHDR chunk.
std::uint64_t png_decode_bytes(std::span<const std::uint8_t> bytes, const std::string& label);

/// Decodes a PNG (any bit depth/colour type stb_image supports) into RGB8. Throws InputError
/// ("LABEL: error: not a readable PNG: REASON") on malformed data, and before allocating anything
/// when png_decode_bytes() exceeds the memory budget (core/memory_budget.h); `label` names the
/// source.
Image decode_png(std::span<const std::uint8_t> bytes, const std::string& label = "<memory>");

/// Reads and decodes a PNG file. Throws InputError ("PATH: error: ...") when it cannot.
Image read_png(const std::filesystem::path& path);

/// The tEXt chunks of a PNG in file order. Throws InputError when the data is not a PNG or a
/// chunk is truncated or fails its CRC.
std::vector<PngText> read_png_text(std::span<const std::uint8_t> bytes,
                                   const std::string& label = "<memory>");

/// CRC-32 (ISO 3309 / PNG polynomial 0xEDB88320) of `bytes`, continuing from `crc` (0 to start).
std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc = 0);

}  // namespace auvplan::render
