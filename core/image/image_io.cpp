#include "murk/core/image/image_io.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace murk::image {

namespace {
template <class T>
Bytes encode(const char* format, int width, int height, int channels, OIIO::TypeDesc type,
             const std::vector<std::string>* names, const std::vector<T>& pixels) {
  const std::string what = std::string(format) + " encoding";
  if (width <= 0 || height <= 0 || channels <= 0 || pixels.size() != std::size_t(width) * height * channels)
    throw std::runtime_error(what + ": pixel count does not match the image size");
  // The file name only picks the writer; the bytes go to the memory proxy.
  const std::string name = std::string("frame.") + format;
  auto out = OIIO::ImageOutput::create(name);
  if (!out) throw std::runtime_error(what + ": no image writer");
  Bytes bytes;
  OIIO::Filesystem::IOVecOutput proxy(bytes);
  OIIO::ImageSpec spec(width, height, channels, type);
  if (names) spec.channelnames = *names;
  void* proxy_ptr = &proxy;
  spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy_ptr);
  if (!out->open(name, spec) || !out->write_image(type, pixels.data()) || !out->close())
    throw std::runtime_error(what + ": " + out->geterror());
  return bytes;
}

FloatImage read(OIIO::ImageInput* in, const std::string& what) {
  const OIIO::ImageSpec& spec = in->spec();
  FloatImage img;
  img.width = spec.width;
  img.height = spec.height;
  img.channel_names = spec.channelnames;
  img.pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
    throw std::runtime_error(what + ": " + in->geterror());
  in->close();
  return img;
}
}  // namespace

Bytes encode_exr(int width, int height, const std::vector<std::string>& names, const std::vector<float>& pixels) {
  return encode("exr", width, height, static_cast<int>(names.size()), OIIO::TypeDesc::FLOAT, &names, pixels);
}

Bytes encode_png8(int width, int height, int channels, const std::vector<std::uint8_t>& pixels) {
  return encode("png", width, height, channels, OIIO::TypeDesc::UINT8, nullptr, pixels);
}

Bytes encode_png16(int width, int height, int channels, const std::vector<std::uint16_t>& pixels) {
  return encode("png", width, height, channels, OIIO::TypeDesc::UINT16, nullptr, pixels);
}

void write_bytes(const std::string& path, const Bytes& bytes) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    os.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    if (!os.flush()) throw std::runtime_error(path + ": cannot write");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path + ": " + ec.message());
}

void write_exr(const std::string& path, int width, int height, const std::vector<std::string>& names,
               const std::vector<float>& pixels) {
  write_bytes(path, encode_exr(width, height, names, pixels));
}

void write_png8(const std::string& path, int width, int height, int channels, const std::vector<std::uint8_t>& pixels) {
  write_bytes(path, encode_png8(width, height, channels, pixels));
}

void write_png16(const std::string& path, int width, int height, int channels,
                 const std::vector<std::uint16_t>& pixels) {
  write_bytes(path, encode_png16(width, height, channels, pixels));
}

FloatImage read_float_image(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(path + ": " + OIIO::geterror());
  return read(in.get(), path);
}

FloatImage decode_float_image(const Bytes& bytes, const std::string& format) {
  OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
  OIIO::ImageSpec config;
  void* proxy_ptr = &proxy;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy_ptr);
  auto in = OIIO::ImageInput::open("image." + format, &config);
  if (!in) throw std::runtime_error(format + " decoding: " + OIIO::geterror());
  return read(in.get(), format + " decoding");
}

}  // namespace murk::image
