#include "analysis/svg/png_image.hpp"

#include <zlib.h>

#include <array>
#include <cstdlib>
#include <stdexcept>

namespace sarbench {

namespace {

void put_u32(std::string& out, std::uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<char>((v >> s) & 0xff));
}

void chunk(std::string& out, const char* type, const std::string& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  put_u32(out, static_cast<std::uint32_t>(
                   crc32(0L, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()))));
}

std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return static_cast<std::uint8_t>(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

}  // namespace

std::string png_grey_alpha(const std::vector<std::uint8_t>& px, std::size_t width, std::size_t height) {
  if (width == 0 || height == 0 || px.size() != 2 * width * height)
    throw std::invalid_argument("png: the pixels do not match width x height");
  const std::size_t stride = 2 * width;
  std::string raw;
  raw.reserve((stride + 1) * height);
  for (std::size_t y = 0; y < height; ++y) {
    raw.push_back(4);  // Paeth
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= 2 ? px[y * stride + x - 2] : 0;
      const int b = y > 0 ? px[(y - 1) * stride + x] : 0;
      const int c = x >= 2 && y > 0 ? px[(y - 1) * stride + x - 2] : 0;
      raw.push_back(static_cast<char>(static_cast<std::uint8_t>(px[y * stride + x] - paeth(a, b, c))));
    }
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), 9) != Z_OK)
    throw std::runtime_error("png: zlib could not compress the image");
  packed.resize(size);
  std::string out = "\x89PNG\r\n\x1a\n";
  std::string header;
  put_u32(header, static_cast<std::uint32_t>(width));
  put_u32(header, static_cast<std::uint32_t>(height));
  header += std::string("\x08\x04\x00\x00\x00", 5);  // 8 bits, grey + alpha, deflate, filters, no interlace
  chunk(out, "IHDR", header);
  chunk(out, "IDAT", packed);
  chunk(out, "IEND", "");
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t b0 = static_cast<std::uint8_t>(bytes[i]);
    const std::uint32_t b1 = i + 1 < bytes.size() ? static_cast<std::uint8_t>(bytes[i + 1]) : 0;
    const std::uint32_t b2 = i + 2 < bytes.size() ? static_cast<std::uint8_t>(bytes[i + 2]) : 0;
    const std::uint32_t v = (b0 << 16) | (b1 << 8) | b2;
    out.push_back(digits[(v >> 18) & 63]);
    out.push_back(digits[(v >> 12) & 63]);
    out.push_back(i + 1 < bytes.size() ? digits[(v >> 6) & 63] : '=');
    out.push_back(i + 2 < bytes.size() ? digits[v & 63] : '=');
  }
  return out;
}

std::string png_data_uri(const std::vector<std::uint8_t>& grey_alpha, std::size_t width, std::size_t height) {
  return "data:image/png;base64," + base64(png_grey_alpha(grey_alpha, width, height));
}

}  // namespace sarbench
