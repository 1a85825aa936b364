#include "experiments/areas/raster_file.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "experiments/areas/vector_file.hpp"

namespace sarbench {

namespace {

// The value of `key` in the header dictionary, as the text up to the next
// top-level ',' or '}' ("'<f8'", "False", "(659, 660)").
std::string dict_value(const std::string& header, const std::string& key) {
  const std::string quoted[2] = {"'" + key + "'", "\"" + key + "\""};
  std::size_t at = std::string::npos;
  for (const std::string& q : quoted)
    if ((at = header.find(q)) != std::string::npos) {
      at += q.size();
      break;
    }
  if (at == std::string::npos) throw std::runtime_error("bad .npy header: no '" + key + "'");
  at = header.find(':', at);
  if (at == std::string::npos) throw std::runtime_error("bad .npy header: no value for '" + key + "'");
  ++at;
  int depth = 0;
  std::size_t end = at;
  for (; end < header.size(); ++end) {
    const char c = header[end];
    if (c == '(' || c == '[') ++depth;
    else if (c == ')' || c == ']') --depth;
    else if ((c == ',' || c == '}') && depth == 0) break;
  }
  std::string v = header.substr(at, end - at);
  const auto first = v.find_first_not_of(" \t"), last = v.find_last_not_of(" \t");
  return first == std::string::npos ? "" : v.substr(first, last - first + 1);
}

}  // namespace

RasterData read_npy(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("no such file " + path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0)
    throw std::runtime_error("not a .npy file (bad magic): " + path);
  const auto major = static_cast<unsigned char>(bytes[6]);
  std::size_t header_len = 0, offset = 0;
  if (major == 1) {
    header_len = static_cast<unsigned char>(bytes[8]) | (static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8);
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw std::runtime_error("bad .npy header (truncated): " + path);
    for (int i = 0; i < 4; ++i)
      header_len |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
    offset = 12;
  } else {
    throw std::runtime_error("unsupported .npy version " + std::to_string(major) + ": " + path);
  }
  if (offset + header_len > bytes.size()) throw std::runtime_error("bad .npy header (truncated): " + path);
  const std::string header = bytes.substr(offset, header_len);
  if (header.find('{') == std::string::npos) throw std::runtime_error("bad .npy header (no dictionary): " + path);
  const std::string descr = dict_value(header, "descr");
  std::size_t item = 0;
  if (descr == "'<f8'" || descr == "\"<f8\"") item = 8;
  else if (descr == "'<f4'" || descr == "\"<f4\"") item = 4;
  else throw std::runtime_error(".npy dtype " + descr + " is not little-endian float64 or float32: " + path);
  if (dict_value(header, "fortran_order") != "False")
    throw std::runtime_error(".npy data is not in C order (fortran_order is not False): " + path);
  const std::string shape = dict_value(header, "shape");
  std::size_t dims[2] = {0, 0};
  int n = 0;
  {
    std::size_t i = 0;
    if (shape.empty() || shape.front() != '(') throw std::runtime_error("bad .npy shape " + shape + ": " + path);
    ++i;
    while (i < shape.size()) {
      while (i < shape.size() && (shape[i] == ' ' || shape[i] == ',')) ++i;
      if (i < shape.size() && shape[i] == ')') break;
      std::size_t j = i;
      while (j < shape.size() && shape[j] >= '0' && shape[j] <= '9') ++j;
      if (j == i) throw std::runtime_error("bad .npy shape " + shape + ": " + path);
      // More than 19 digits cannot be a real shape (and would overflow stoull).
      if (j - i > 19)
        throw std::runtime_error(".npy shape " + shape + " has a dimension of " + std::to_string(j - i) +
                                 " digits: the header is corrupt: " + path);
      if (n < 2) dims[n] = std::stoull(shape.substr(i, j - i));
      ++n;
      i = j;
    }
  }
  if (n != 2) throw std::runtime_error(".npy shape " + shape + " is not 2-D: " + path);
  RasterData r;
  r.rows = dims[0];
  r.cols = dims[1];
  const std::size_t data = offset + header_len;
  if (r.rows == 0 || r.cols == 0) throw std::runtime_error(".npy array is empty: " + path);
  // Overflow-safe: a shape whose byte count wraps must not pass the size
  // check (the cells would then be read past the end of the data).
  std::size_t cells = 0, want = 0;
  const bool wraps = __builtin_mul_overflow(r.rows, r.cols, &cells) || __builtin_mul_overflow(cells, item, &want);
  if (wraps || bytes.size() - data != want)
    throw std::runtime_error(".npy data is " + std::to_string(bytes.size() - data) + " bytes, the shape " + shape +
                             " needs " + (wraps ? std::string("more than 2^64 bytes") : std::to_string(want) + " bytes") +
                             " (a corrupt header, or the file cut short?): " + path);
  r.values.resize(r.rows * r.cols);
  for (std::size_t i = 0; i < r.values.size(); ++i) {
    if (item == 8) {
      std::uint64_t u = 0;
      for (int b = 0; b < 8; ++b) u |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[data + 8 * i + b])) << (8 * b);
      std::memcpy(&r.values[i], &u, 8);
    } else {
      std::uint32_t u = 0;
      for (int b = 0; b < 4; ++b) u |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[data + 4 * i + b])) << (8 * b);
      float f;
      std::memcpy(&f, &u, 4);
      r.values[i] = f;
    }
  }
  return r;
}

RasterData read_raster_file(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".npy") return read_npy(path);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("no such file " + path);
  using ReadFn = int (*)(const char*, RasterData*, std::string*);
  const auto fn = reinterpret_cast<ReadFn>(gis_module_symbol("sarbench_gis_read_raster"));
  RasterData out;
  std::string error;
  if (fn(path.c_str(), &out, &error) != 0) throw std::runtime_error(error);
  return out;
}

}  // namespace sarbench
