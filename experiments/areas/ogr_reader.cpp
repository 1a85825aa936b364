// GDAL/OGR behind one C entry point, built as its own module
// (libsarbench_gis.so) that sarbench opens on the first GIS file: GDAL and
// the hundred libraries it pulls in are then loaded only by runs that read
// one, not by every start of sarbench (its worker processes included).
#include <gdal/ogrsf_frmts.h>

#include "experiments/areas/vector_file.hpp"

#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace sarbench {

namespace {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};

void read_rings(const OGRPolygon& poly, OGRCoordinateTransformation* to_wgs84, VectorFeature& f) {
  auto ring_points = [&](const OGRLinearRing* ring) {
    std::vector<GeoPoint> out;
    const int n = ring->getNumPoints();
    for (int i = 0; i < n; ++i) {
      double x = ring->getX(i), y = ring->getY(i);
      if (to_wgs84 && !to_wgs84->Transform(1, &x, &y)) throw std::runtime_error("cannot transform a vertex to WGS84");
      out.push_back({y, x, 0.0});  // traditional GIS order: x = longitude
    }
    if (out.size() > 1 && out.front().lat_deg == out.back().lat_deg && out.front().lon_deg == out.back().lon_deg)
      out.pop_back();  // files close their rings; ours are open
    return out;
  };
  f.rings.push_back(ring_points(poly.getExteriorRing()));
  for (int i = 0; i < poly.getNumInteriorRings(); ++i) f.rings.push_back(ring_points(poly.getInteriorRing(i)));
}

}  // namespace

std::vector<VectorFeature> read_with_ogr(const std::string& path) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("no such file " + path);
  std::unique_ptr<GDALDataset, DatasetCloser> ds(
      static_cast<GDALDataset*>(GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) throw std::runtime_error("GDAL cannot read " + path + " as a vector file: " + CPLGetLastErrorMsg());
  OGRSpatialReference wgs84;
  wgs84.importFromEPSG(4326);
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::vector<VectorFeature> out;
  for (OGRLayer* layer : ds->GetLayers()) {
    std::unique_ptr<OGRCoordinateTransformation> to_wgs84;
    if (const OGRSpatialReference* srs = layer->GetSpatialRef()) {
      OGRSpatialReference source(*srs);
      source.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
      if (!source.IsSame(&wgs84)) {
        to_wgs84.reset(OGRCreateCoordinateTransformation(&source, &wgs84));
        if (!to_wgs84) throw std::runtime_error(path + ": cannot transform its CRS to WGS84");
      }
    }
    layer->ResetReading();
    for (auto& feature : *layer) {
      VectorFeature f;
      f.index = out.size();
      for (int i = 0; i < feature->GetFieldCount(); ++i) {
        const std::string key = feature->GetFieldDefnRef(i)->GetNameRef();
        if (feature->IsFieldSetAndNotNull(i)) f.fields[key] = feature->GetFieldAsString(i);
      }
      for (const char* key : {"name", "Name", "NAME"})
        if (f.fields.count(key)) {
          f.name = f.fields[key];
          break;
        }
      const OGRGeometry* g = feature->GetGeometryRef();
      f.geometry_type = g ? OGRGeometryTypeToName(g->getGeometryType()) : "none";
      if (g && wkbFlatten(g->getGeometryType()) == wkbPolygon) {
        read_rings(*g->toPolygon(), to_wgs84.get(), f);
      } else if (g && wkbFlatten(g->getGeometryType()) == wkbMultiPolygon && g->toMultiPolygon()->getNumGeometries() == 1) {
        read_rings(*g->toMultiPolygon()->getGeometryRef(0), to_wgs84.get(), f);
      }
      out.push_back(std::move(f));
    }
  }
  return out;
}

}  // namespace sarbench

// Returns 0 and fills `out`, or 1 and sets `error`.
extern "C" __attribute__((visibility("default"))) int sarbench_gis_read(const char* path,
                                                                         std::vector<sarbench::VectorFeature>* out,
                                                                         std::string* error) {
  try {
    *out = sarbench::read_with_ogr(path);
    return 0;
  } catch (const std::exception& e) {
    *error = e.what();
    return 1;
  }
}
