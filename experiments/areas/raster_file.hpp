#pragma once
// Rasters for target priors: NumPy .npy files (SAREnv's probability maps)
// through a small reader of the documented format (magic, version, header
// dictionary, raw C-order data; float64 or float32, little-endian, 2-D),
// and any raster GDAL reads (GeoTIFF, ESRI ASCII grid, ...) through the GIS
// module, like vector files.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace sarbench {

struct RasterData {
  std::size_t rows = 0, cols = 0;
  std::vector<double> values;  // rows x cols as stored: row 0 first
  // GDAL rasters: the affine geotransform (x = g0 + col g1 + row g2,
  // y = g3 + col g4 + row g5 for the cell's top-left corner) and the CRS.
  bool georeferenced = false;
  std::array<double, 6> geotransform{};
  std::string crs_wkt;
  bool has_nodata = false;
  double nodata = 0.0;
  // With a CRS: the raster's outer corners in WGS84 (south-west, south-east,
  // north-east, north-west; the cell grid's corners, for a north-up raster).
  bool has_wgs84_corners = false;
  std::array<double, 8> corners_lon_lat{};  // lon, lat of each corner in turn
};

// Throws std::runtime_error naming what is wrong (the caller adds the
// scenario location).
RasterData read_npy(const std::string& path);
// .npy by read_npy, anything else through GDAL.
RasterData read_raster_file(const std::string& path);

}  // namespace sarbench
