#include "murk/core/image/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

namespace murk::image {
namespace {

TEST(ImageIo, Png8RoundTripsExactly) {
  std::mt19937 rng(3);
  std::vector<std::uint8_t> px(7 * 5 * 3);
  for (auto& v : px) v = static_cast<std::uint8_t>(rng() & 0xff);
  const FloatImage img = decode_float_image(encode_png8(7, 5, 3, px), "png");
  ASSERT_EQ(img.width, 7);
  ASSERT_EQ(img.height, 5);
  ASSERT_EQ(img.pixels.size(), px.size());
  for (std::size_t i = 0; i < px.size(); ++i) EXPECT_EQ(std::lround(img.pixels[i] * 255.0f), px[i]) << "i=" << i;
}

// A camera-sized frame: smooth gradients with noise, as frames are, in colour
// (8 bit) and grey (16 bit); large enough that the encoder splits its work.
TEST(ImageIo, CameraSizedFramesRoundTripExactly) {
  std::mt19937 rng(7);
  const int w = 640, h = 480;
  std::vector<std::uint8_t> rgb(std::size_t(w) * h * 3);
  std::vector<std::uint16_t> grey(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      for (int c = 0; c < 3; ++c) rgb[3 * i + c] = static_cast<std::uint8_t>((x / 3 + y / 2 + 40 * c + rng() % 7) & 0xff);
      grey[i] = static_cast<std::uint16_t>(60 * x + 17 * y + rng() % 300);
    }
  const FloatImage a = decode_float_image(encode_png8(w, h, 3, rgb), "png");
  ASSERT_EQ(a.pixels.size(), rgb.size());
  std::size_t bad = 0;
  for (std::size_t i = 0; i < rgb.size(); ++i) bad += std::lround(a.pixels[i] * 255.0f) != rgb[i];
  EXPECT_EQ(bad, 0u) << "8-bit samples that did not round-trip";
  const FloatImage b = decode_float_image(encode_png16(w, h, 1, grey), "png");
  ASSERT_EQ(b.pixels.size(), grey.size());
  bad = 0;
  for (std::size_t i = 0; i < grey.size(); ++i) bad += std::lround(b.pixels[i] * 65535.0f) != grey[i];
  EXPECT_EQ(bad, 0u) << "16-bit samples that did not round-trip";
}

TEST(ImageIo, Png16AndExrRoundTrip) {
  std::mt19937 rng(5);
  std::vector<std::uint16_t> p16(4 * 6);
  for (auto& v : p16) v = static_cast<std::uint16_t>(rng() & 0xffff);
  const FloatImage a = decode_float_image(encode_png16(4, 6, 1, p16), "png");
  for (std::size_t i = 0; i < p16.size(); ++i) EXPECT_EQ(std::lround(a.pixels[i] * 65535.0f), p16[i]) << "i=" << i;
  std::vector<float> f(3 * 2 * 2);
  for (auto& v : f) v = std::uniform_real_distribution<float>(-1e3f, 1e3f)(rng);
  const FloatImage b = decode_float_image(encode_exr(3, 2, {"400nm", "420nm"}, f), "exr");
  // EXR keeps channels sorted by name; these already are.
  EXPECT_EQ(b.channel_names, (std::vector<std::string>{"400nm", "420nm"}));
  EXPECT_EQ(b.pixels, f);
}

TEST(ImageIo, FilesHoldTheEncodedBytes) {
  const std::vector<std::uint8_t> px{1, 2, 3, 4, 250, 251};
  const auto path = (std::filesystem::temp_directory_path() / "murk_image_io_test.png").string();
  write_png8(path, 3, 2, 1, px);
  std::ifstream is(path, std::ios::binary);
  const Bytes file((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  EXPECT_EQ(file, encode_png8(3, 2, 1, px));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove(path);
}

TEST(ImageIo, MismatchedSizeIsAnError) {
  EXPECT_THROW(encode_png8(3, 3, 1, std::vector<std::uint8_t>(8)), std::runtime_error);
  EXPECT_THROW(decode_float_image(Bytes{1, 2, 3}, "png"), std::runtime_error);
}

}  // namespace
}  // namespace murk::image
