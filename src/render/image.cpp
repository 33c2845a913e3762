// SPDX-License-Identifier: MIT
#include "render/image.h"

#include <array>
#include <cassert>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "render/stb_wrappers.h"

namespace auvplan::render {
namespace {

std::uint8_t to_byte(float v) {
  const float c = std::clamp(v, 0.0f, 1.0f);
  return static_cast<std::uint8_t>(std::lround(c * 255.0f));
}

constexpr std::array<std::uint8_t, 8> kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

std::uint32_t read_be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

void append_be32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 24));
  out.push_back(static_cast<std::uint8_t>(v >> 16));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}

// One PNG chunk: length, type, data, CRC over type + data.
std::vector<std::uint8_t> make_text_chunk(const PngText& entry) {
  const auto& [key, text] = entry;
  if (key.empty() || key.size() > 79 || key.find('\0') != std::string::npos) {
    throw std::invalid_argument(
        fmt::format("png.text keyword must be 1-79 bytes without NUL, got '{}'", key));
  }
  if (text.find('\0') != std::string::npos) {
    throw std::invalid_argument(fmt::format("png.text['{}'] must not contain NUL", key));
  }
  std::vector<std::uint8_t> body;  // type + data
  body.insert(body.end(), {'t', 'E', 'X', 't'});
  body.insert(body.end(), key.begin(), key.end());
  body.push_back(0);
  body.insert(body.end(), text.begin(), text.end());
  std::vector<std::uint8_t> chunk;
  append_be32(chunk, static_cast<std::uint32_t>(body.size() - 4));
  chunk.insert(chunk.end(), body.begin(), body.end());
  append_be32(chunk, crc32(body));
  return chunk;
}

// pHYs: pixels per unit in x and y, unit 1 = metre.
std::vector<std::uint8_t> make_phys_chunk(double dpi) {
  const auto ppm = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
  std::vector<std::uint8_t> body{'p', 'H', 'Y', 's'};
  append_be32(body, ppm);
  append_be32(body, ppm);
  body.push_back(1);
  std::vector<std::uint8_t> chunk;
  append_be32(chunk, 9);
  chunk.insert(chunk.end(), body.begin(), body.end());
  append_be32(chunk, crc32(body));
  return chunk;
}

}  // namespace

Image::Image(int width, int height, Color fill) : width_(width), height_(height) {
  if (width < 0 || height < 0) {
    throw std::invalid_argument(fmt::format("image size must be >= 0, got {}x{}", width, height));
  }
  pixels_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  const std::uint8_t r = to_byte(fill.r), g = to_byte(fill.g), b = to_byte(fill.b);
  for (std::size_t i = 0; i < pixels_.size(); i += 3) {
    pixels_[i] = r;
    pixels_[i + 1] = g;
    pixels_[i + 2] = b;
  }
}

const std::uint8_t* Image::at(int x, int y) const {
  assert(x >= 0 && x < width_ && y >= 0 && y < height_);
  return pixels_.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                           static_cast<std::size_t>(x)) *
                              3;
}

std::uint8_t* Image::at(int x, int y) {
  return const_cast<std::uint8_t*>(static_cast<const Image*>(this)->at(x, y));
}

Color Image::color_at(int x, int y) const {
  const std::uint8_t* p = at(x, y);
  return Color::rgb8(p[0], p[1], p[2]);
}

void Image::set(int x, int y, Color c) {
  std::uint8_t* p = at(x, y);
  p[0] = to_byte(c.r);
  p[1] = to_byte(c.g);
  p[2] = to_byte(c.b);
}

void PngOptions::validate() const {
  if (compression_level < 1 || compression_level > 9) {
    throw std::invalid_argument(
        fmt::format("png.compression_level must be in [1, 9], got {}", compression_level));
  }
  if (!(dpi >= 0.0) || dpi > 1e6)
    throw std::invalid_argument(fmt::format("png.dpi must be in [0, 1e6], got {}", dpi));
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes, std::uint32_t crc) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1U) ? 0xEDB88320U ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (std::uint8_t b : bytes) crc = table[(crc ^ b) & 0xFFU] ^ (crc >> 8);
  return ~crc;
}

std::vector<std::uint8_t> encode_png(const Image& image, const PngOptions& options) {
  options.validate();
  if (image.empty()) throw std::invalid_argument("cannot encode an empty image as PNG");
  std::vector<std::vector<std::uint8_t>> chunks;
  if (options.dpi > 0.0) chunks.push_back(make_phys_chunk(options.dpi));
  for (const PngText& t : options.text) chunks.push_back(make_text_chunk(t));

  std::vector<std::uint8_t> png = detail::stb_encode_png_rgb(
      image.pixels().data(), image.width(), image.height(), options.compression_level);
  // stb writes signature (8) + IHDR (4 + 4 + 13 + 4 = 25): insert the tEXt chunks right after.
  constexpr std::size_t kAfterIhdr = 8 + 25;
  if (png.size() < kAfterIhdr ||
      std::string_view(reinterpret_cast<const char*>(&png[12]), 4) != "IHDR") {
    throw std::runtime_error("stb_image_write produced an unexpected PNG layout");
  }
  // Sized up front and filled with memcpy (GCC 12 warns falsely about chained vector inserts).
  std::size_t extra = 0;
  for (const auto& c : chunks) extra += c.size();
  std::vector<std::uint8_t> out(png.size() + extra);
  std::uint8_t* dst = out.data();
  std::memcpy(dst, png.data(), kAfterIhdr);
  dst += kAfterIhdr;
  for (const auto& c : chunks) {
    std::memcpy(dst, c.data(), c.size());
    dst += c.size();
  }
  std::memcpy(dst, png.data() + kAfterIhdr, png.size() - kAfterIhdr);
  return out;
}

void write_png(const std::filesystem::path& path, const Image& image, const PngOptions& options) {
  const std::vector<std::uint8_t> bytes = encode_png(image, options);
  write_file_atomically(path, std::span<const unsigned char>(bytes.data(), bytes.size()));
}

std::uint64_t png_decode_bytes(std::span<const std::uint8_t> bytes, const std::string& label) {
  // Signature, then IHDR: length 13, "IHDR", width, height, bit depth, colour type, ...
  if (bytes.size() < 8 + 8 + 13 ||
      !std::equal(kPngSignature.begin(), kPngSignature.end(), bytes.begin())) {
    throw InputError(fmt::format("{}: error: not a readable PNG: bad signature", label));
  }
  if (read_be32(&bytes[8]) != 13 || std::memcmp(&bytes[12], "IHDR", 4) != 0) {
    throw InputError(
        fmt::format("{}: error: not a readable PNG: the first chunk is not IHDR", label));
  }
  const std::uint64_t w = read_be32(&bytes[16]), h = read_be32(&bytes[20]);
  const unsigned depth = bytes[24], colour = bytes[25];
  if (w == 0 || h == 0 || w > 0x7fffffffu || h > 0x7fffffffu) {
    throw InputError(fmt::format("{}: error: not a readable PNG: {} x {} pixels", label, w, h));
  }
  const unsigned channels = colour == 2 ? 3 : colour == 4 ? 2 : colour == 6 ? 4 : 1;
  // The inflated scanlines (a filter byte each), stb's image at the file's channels and depth, its
  // RGB conversion, and the two RGB copies on the way into an Image.
  const std::uint64_t row = (saturating_product(w, channels, depth) + 7) / 8 + 1;
  const std::uint64_t bytes_per_pixel = std::uint64_t{channels} * (depth > 8 ? 2U : 1U);
  return saturating_product(row, h) + saturating_product(w, h, bytes_per_pixel) +
         saturating_product(w, h, std::uint64_t{9});
}

Image decode_png(std::span<const std::uint8_t> bytes, const std::string& label) {
  // Sized from IHDR before stb allocates anything: a 420 KB file can claim 40000 x 40000 pixels.
  const std::uint64_t need = png_decode_bytes(bytes, label);
  require_memory(
      label,
      fmt::format("decoding a PNG of {} x {} pixels", read_be32(&bytes[16]), read_be32(&bytes[20])),
      need);
  int w = 0, h = 0;
  std::string reason;
  std::vector<std::uint8_t> rgb = detail::stb_decode_rgb(bytes, w, h, reason);
  if (rgb.empty())
    throw InputError(fmt::format("{}: error: not a readable PNG: {}", label, reason));
  Image img(w, h);
  std::copy(rgb.begin(), rgb.end(), img.pixels().begin());
  return img;
}

Image read_png(const std::filesystem::path& path) {
  const std::string data = read_file(path);
  return decode_png(std::span<const std::uint8_t>(
                        reinterpret_cast<const std::uint8_t*>(data.data()), data.size()),
                    path.string());
}

std::vector<PngText> read_png_text(std::span<const std::uint8_t> bytes, const std::string& label) {
  if (bytes.size() < 8 || !std::equal(kPngSignature.begin(), kPngSignature.end(), bytes.begin())) {
    throw InputError(fmt::format("{}: error: not a PNG (bad signature)", label));
  }
  std::vector<PngText> out;
  std::size_t pos = 8;
  while (pos + 12 <= bytes.size()) {
    const std::uint32_t length = read_be32(&bytes[pos]);
    if (length > bytes.size() - pos - 12) {
      throw InputError(fmt::format("{}: error: truncated PNG chunk at byte {}", label, pos));
    }
    const std::span<const std::uint8_t> body = bytes.subspan(pos + 4, 4 + std::size_t{length});
    if (crc32(body) != read_be32(&bytes[pos + 8 + length])) {
      throw InputError(fmt::format("{}: error: PNG chunk CRC mismatch at byte {}", label, pos));
    }
    const std::string_view type(reinterpret_cast<const char*>(body.data()), 4);
    if (type == "tEXt") {
      const std::string_view data(reinterpret_cast<const char*>(body.data()) + 4, length);
      const std::size_t nul = data.find('\0');
      if (nul == std::string_view::npos) {
        throw InputError(
            fmt::format("{}: error: tEXt chunk without keyword at byte {}", label, pos));
      }
      out.emplace_back(std::string(data.substr(0, nul)), std::string(data.substr(nul + 1)));
    }
    if (type == "IEND") break;
    pos += 12 + std::size_t{length};
  }
  return out;
}

}  // namespace auvplan::render
