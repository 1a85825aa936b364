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
#include <string>
#include <vector>

namespace sarbench {

namespace {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};

void read_rings(const OGRPolygon& poly, OGRCoordinateTransformation* to_wgs84,
                std::vector<std::vector<GeoPoint>>& rings) {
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
  rings.push_back(ring_points(poly.getExteriorRing()));
  for (int i = 0; i < poly.getNumInteriorRings(); ++i) rings.push_back(ring_points(poly.getInteriorRing(i)));
}

// GDAL's and PROJ's messages while reading one file, gathered instead of
// printed: folded into sarbench's one line when the file is refused.
struct GdalMessages {
  std::vector<std::string> lines;
  std::vector<std::string> failures;  // CE_Failure and worse
  GdalMessages() { CPLPushErrorHandlerEx(collect, this); }
  ~GdalMessages() { CPLPopErrorHandler(); }
  GdalMessages(const GdalMessages&) = delete;
  GdalMessages& operator=(const GdalMessages&) = delete;
  static void CPL_STDCALL collect(CPLErr cls, CPLErrorNum, const char* msg) {
    auto* self = static_cast<GdalMessages*>(CPLGetErrorHandlerUserData());
    if (!self || !msg || !*msg) return;
    if (cls >= CE_Warning) self->lines.emplace_back(msg);
    if (cls >= CE_Failure) self->failures.emplace_back(msg);
  }
  bool about_crs() const {
    for (const std::string& l : failures)
      for (const char* word : {"PROJ", "crs", "CRS", "SRS", "EPSG"})
        if (l.find(word) != std::string::npos) return true;
    return false;
  }
  std::string joined() const {
    std::string out;
    for (const std::string& l : lines) out += (out.empty() ? "" : "; ") + l;
    return out;
  }
};

}  // namespace

std::vector<VectorFeature> read_with_ogr(const std::string& path) {
  static std::once_flag registered;
  std::call_once(registered, [] { GDALAllRegister(); });
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error("no such file " + path);
  GdalMessages messages;
  std::unique_ptr<GDALDataset, DatasetCloser> ds(
      static_cast<GDALDataset*>(GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) {
    const std::string why = messages.joined();
    throw std::runtime_error("GDAL cannot read " + path + " as a vector file: " +
                             (why.empty() ? std::string("empty, truncated or not a format it knows") : why));
  }
  OGRSpatialReference wgs84;
  wgs84.importFromEPSG(4326);
  wgs84.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  std::vector<VectorFeature> out;
  for (OGRLayer* layer : ds->GetLayers()) {
    std::unique_ptr<OGRCoordinateTransformation> to_wgs84;
    const OGRSpatialReference* srs = layer->GetSpatialRef();
    // A CRS the file names but PROJ cannot resolve: the drivers fall back
    // to WGS84 (GeoJSON) or to none; either would be a silent guess.
    if (messages.about_crs())
      throw std::runtime_error(path + ": its CRS cannot be resolved (" + messages.joined() +
                               "): a typo in the EPSG code, or a CRS this PROJ does not know? Reproject the file "
                               "(ogr2ogr -t_srs EPSG:4326) or fix its \"crs\"");
    if (srs) {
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
        read_rings(*g->toPolygon(), to_wgs84.get(), f.rings);
      } else if (g && wkbFlatten(g->getGeometryType()) == wkbMultiPolygon && !g->toMultiPolygon()->IsEmpty()) {
        const OGRMultiPolygon& multi = *g->toMultiPolygon();
        read_rings(*multi.getGeometryRef(0), to_wgs84.get(), f.rings);
        for (int i = 1; i < multi.getNumGeometries(); ++i) {
          f.more_polygons.emplace_back();
          read_rings(*multi.getGeometryRef(i), to_wgs84.get(), f.more_polygons.back());
        }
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
