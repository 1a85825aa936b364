// Raster reading for target priors, part of the GIS module
// (libsarbench_gis.so) like the OGR reader: band 1 of any raster GDAL
// opens, with its geotransform, CRS and no-data value.
#include <gdal/gdal_priv.h>

#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "experiments/areas/raster_file.hpp"

namespace sarbench {
namespace {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};

RasterData read_with_gdal(const std::string& path) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("no such file " + path);
  std::unique_ptr<GDALDataset, DatasetCloser> ds(
      static_cast<GDALDataset*>(GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) throw std::runtime_error("GDAL cannot read " + path + " as a raster: " + CPLGetLastErrorMsg());
  if (ds->GetRasterCount() < 1) throw std::runtime_error(path + " has no raster band");
  GDALRasterBand* band = ds->GetRasterBand(1);
  RasterData r;
  r.cols = static_cast<std::size_t>(ds->GetRasterXSize());
  r.rows = static_cast<std::size_t>(ds->GetRasterYSize());
  try {
    r.values.resize(r.rows * r.cols);
  } catch (const std::bad_alloc&) {
    throw std::runtime_error("raster " + path + " of " + std::to_string(r.cols) + " x " + std::to_string(r.rows) +
                             " cells does not fit in memory");
  }
  if (band->RasterIO(GF_Read, 0, 0, static_cast<int>(r.cols), static_cast<int>(r.rows), r.values.data(),
                     static_cast<int>(r.cols), static_cast<int>(r.rows), GDT_Float64, 0, 0) != CE_None)
    throw std::runtime_error("GDAL cannot read the cells of " + path + ": " + CPLGetLastErrorMsg());
  int has = 0;
  const double nodata = band->GetNoDataValue(&has);
  r.has_nodata = has != 0;
  r.nodata = nodata;
  double g[6];
  if (ds->GetGeoTransform(g) == CE_None) {
    r.georeferenced = true;
    for (int i = 0; i < 6; ++i) r.geotransform[i] = g[i];
    if (const OGRSpatialReference* srs = ds->GetSpatialRef()) {
      char* wkt = nullptr;
      srs->exportToWkt(&wkt);
      if (wkt) r.crs_wkt = wkt;
      CPLFree(wkt);
      OGRSpatialReference source(*srs), wgs84;
      source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
      wgs84.importFromEPSG(4326);
      wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
      std::unique_ptr<OGRCoordinateTransformation> to_wgs84(OGRCreateCoordinateTransformation(&source, &wgs84));
      if (!to_wgs84) throw std::runtime_error(path + ": cannot transform its CRS to WGS84");
      const double cols = static_cast<double>(r.cols), rows = static_cast<double>(r.rows);
      const double px[4] = {0, cols, cols, 0}, py[4] = {rows, rows, 0, 0};  // SW, SE, NE, NW (pixel/line)
      for (int i = 0; i < 4; ++i) {
        double x = g[0] + px[i] * g[1] + py[i] * g[2];
        double y = g[3] + px[i] * g[4] + py[i] * g[5];
        if (!to_wgs84->Transform(1, &x, &y)) throw std::runtime_error(path + ": cannot transform a corner to WGS84");
        r.corners_lon_lat[2 * i] = x;
        r.corners_lon_lat[2 * i + 1] = y;
      }
      r.has_wgs84_corners = true;
    }
  }
  return r;
}

}  // namespace
}  // namespace sarbench

// Returns 0 and fills `out`, or 1 and sets `error`.
extern "C" __attribute__((visibility("default"))) int sarbench_gis_read_raster(const char* path,
                                                                                sarbench::RasterData* out,
                                                                                std::string* error) {
  try {
    *out = sarbench::read_with_gdal(path);
    return 0;
  } catch (const std::exception& e) {
    *error = e.what();
    return 1;
  }
}
