#pragma once
// Images through OpenImageIO: float EXR (any channels, named) and 8/16-bit PNG,
// encoded in memory (the server streams them) or written to files (the same
// bytes). The only place in core/ that links OpenImageIO.

#include <cstdint>
#include <string>
#include <vector>

namespace murk::image {

using Bytes = std::vector<std::uint8_t>;

// Row-major, interleaved channels. Throw std::runtime_error on failure.
Bytes encode_exr(int width, int height, const std::vector<std::string>& channel_names, const std::vector<float>& pixels);
Bytes encode_png8(int width, int height, int channels, const std::vector<std::uint8_t>& pixels);
Bytes encode_png16(int width, int height, int channels, const std::vector<std::uint16_t>& pixels);

// The encoded bytes, written atomically (a temporary file renamed into place).
void write_exr(const std::string& path, int width, int height, const std::vector<std::string>& channel_names,
               const std::vector<float>& pixels);
void write_png8(const std::string& path, int width, int height, int channels, const std::vector<std::uint8_t>& pixels);
void write_png16(const std::string& path, int width, int height, int channels,
                 const std::vector<std::uint16_t>& pixels);
void write_bytes(const std::string& path, const Bytes& bytes);

struct FloatImage {
  int width = 0, height = 0;
  std::vector<std::string> channel_names;
  std::vector<float> pixels;  // 8/16-bit files scaled to [0, 1]
};
FloatImage read_float_image(const std::string& path);
// Decodes an encoded image in memory; `format` is its extension ("png", "exr").
FloatImage decode_float_image(const Bytes& bytes, const std::string& format);

}  // namespace murk::image
