#pragma once
// A grey image with transparency as a PNG (8-bit grey + alpha, zlib
// deflate, each row Paeth-filtered) in a data: URI, for an <image> in an
// SVG: raster layers such as a hillshade stay one small element.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sarbench {

// `grey_alpha`: width x height pixels, row-major from the top, two bytes
// each (grey, alpha). The same pixels give the same bytes.
std::string png_grey_alpha(const std::vector<std::uint8_t>& grey_alpha, std::size_t width, std::size_t height);

std::string base64(const std::string& bytes);

// "data:image/png;base64,...".
std::string png_data_uri(const std::vector<std::uint8_t>& grey_alpha, std::size_t width, std::size_t height);

}  // namespace sarbench
