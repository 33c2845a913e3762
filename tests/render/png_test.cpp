// SPDX-License-Identifier: MIT
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "render/image.h"

namespace auvplan::render {
namespace {

Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x)
      img.set(x, y, Color::rgb8(x * 7 % 256, y * 11 % 256, (x + y) % 256));
  }
  return img;
}

TEST(Crc32, KnownCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc32({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}), 0xCBF43926U);
}

TEST(Png, RoundTripKeepsEveryPixel) {
  const Image img = gradient(37, 23);
  const std::vector<std::uint8_t> png = encode_png(img);
  EXPECT_EQ(decode_png(png), img);
}

TEST(Png, TextChunksReadBackInOrder) {
  const Image img = gradient(8, 8);
  const std::vector<std::uint8_t> png =
      encode_png(img, {.text = {{"Software", "auvplan 0.1.0"}, {"Scenario", "paper/exp1.yaml"}}});
  const std::vector<PngText> text = read_png_text(png);
  ASSERT_EQ(text.size(), 2U);
  EXPECT_EQ(text[0], PngText("Software", "auvplan 0.1.0"));
  EXPECT_EQ(text[1], PngText("Scenario", "paper/exp1.yaml"));
  EXPECT_EQ(decode_png(png), img);  // chunks do not disturb decoders
}

TEST(Png, EncodingIsDeterministic) {
  const Image img = gradient(50, 40);
  EXPECT_EQ(encode_png(img, {.text = {{"k", "v"}}}), encode_png(img, {.text = {{"k", "v"}}}));
}

TEST(Png, CorruptChunkIsReported) {
  std::vector<std::uint8_t> png = encode_png(gradient(4, 4), {.text = {{"Key", "value"}}});
  png[33 + 8 + 2] ^= 0xFF;  // inside the tEXt data
  EXPECT_THAT([&] { read_png_text(png, "x.png"); },
              testing::ThrowsMessage<InputError>(
                  testing::HasSubstr("x.png: error: PNG chunk CRC mismatch")));
}

TEST(Png, BadOptionsNameTheField) {
  EXPECT_THAT([] { encode_png(Image(2, 2), {.compression_level = 0}); },
              testing::ThrowsMessage<std::invalid_argument>(
                  testing::StrEq("png.compression_level must be in [1, 9], got 0")));
  EXPECT_THROW(encode_png(Image(2, 2), {.text = {{"", "x"}}}), std::invalid_argument);
}

TEST(Png, WriteIsAtomicAndReadable) {
  const auto path =
      std::filesystem::path(AUVPLAN_BINARY_DIR) / "render_test_output" / "roundtrip.png";
  const Image img = gradient(16, 9);
  write_png(path, img);
  EXPECT_EQ(read_png(path), img);
}

TEST(Png, GarbageIsAnInputError) {
  const std::vector<std::uint8_t> junk = {1, 2, 3, 4, 5};
  EXPECT_THAT([&] { decode_png(junk, "junk.png"); },
              testing::ThrowsMessage<InputError>(
                  testing::HasSubstr("junk.png: error: not a readable PNG")));
  EXPECT_THROW(read_png_text(junk), InputError);
}

// A PNG bomb: a few hundred bytes whose IHDR claims 40000 x 40000 RGB pixels (4.8 GB once
// decoded, and stb would try). Refused from the header, before anything is allocated.
TEST(Png, ABombIsRefusedFromItsHeader) {
  std::vector<std::uint8_t> png = encode_png(gradient(4, 4));
  auto put_be32 = [&png](std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) png[at + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
  };
  put_be32(16, 40000);
  put_be32(20, 40000);
  put_be32(29, crc32(std::span<const std::uint8_t>(png).subspan(12, 17)));
  EXPECT_GT(png_decode_bytes(png, "bomb.png"), std::uint64_t{4800000000});
  set_memory_budget_bytes(std::uint64_t{1} << 30);
  EXPECT_THAT([&] { decode_png(png, "bomb.png"); },
              testing::ThrowsMessage<InputError>(testing::StrEq(
                  "bomb.png: error: decoding a PNG of 40000 x 40000 pixels needs 22 GiB, more "
                  "than the memory budget of 1.0 GiB (set by --max-memory)")));
  set_memory_budget_bytes(0);
  EXPECT_EQ(decode_png(encode_png(gradient(4, 4))), gradient(4, 4));
}

}  // namespace
}  // namespace auvplan::render
