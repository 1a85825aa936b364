// GDAL/OGR writing a mission's GIS view, built as its own module
// (libsarbench_gis_export.so) behind one C entry point: only an export to
// GeoJSON or KML loads GDAL.
#include <gdal/cpl_vsi.h>
#include <gdal/ogrsf_frmts.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "analysis/mission/mission_gis.hpp"

namespace sarbench {

namespace {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};

// Fails with GDAL's last message when `ok` is false.
void check(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(what + (CPLGetLastErrorMsg()[0] ? std::string(": ") + CPLGetLastErrorMsg() : ""));
}

OGRLinearRing ring_of(const std::vector<GeoPoint>& points) {
  OGRLinearRing ring;
  for (const GeoPoint& p : points) ring.addPoint(p.lon_deg, p.lat_deg);
  ring.closeRings();
  return ring;
}

OGRPolygon polygon_of(const std::vector<std::vector<GeoPoint>>& rings) {
  OGRPolygon poly;
  for (const auto& r : rings) {
    OGRLinearRing ring = ring_of(r);
    poly.addRing(&ring);
  }
  return poly;
}

class Writer {
 public:
  // KML through LIBKML: it takes an altitudeMode per placemark (the path
  // absolute, the polygons on the ground); the plain KML driver has one
  // mode for the whole file.
  Writer(const char* driver_name, const char* path) : kml_(std::string(driver_name) == "KML") {
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(kml_ ? "LIBKML" : driver_name);
    check(driver != nullptr, std::string("GDAL has no ") + (kml_ ? "LIBKML" : driver_name) + " driver");
    ds_.reset(driver->Create(path, 0, 0, 0, GDT_Unknown, nullptr));
    check(ds_ != nullptr, "cannot create the file");
    wgs84_.SetWellKnownGeogCS("WGS84");
    wgs84_.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  }

  // GeoJSON: one layer (one FeatureCollection); KML: one folder per role.
  OGRLayer* layer(const char* name) {
    if (!kml_ && geojson_layer_) return geojson_layer_;
    char** options = nullptr;
    if (!kml_) {
      options = CSLSetNameValue(options, "RFC7946", "YES");
      options = CSLSetNameValue(options, "COORDINATE_PRECISION", "9");  // 0.1 mm; RFC 7946's default 7 is 1 cm
    }
    OGRLayer* l = ds_->CreateLayer(kml_ ? name : "mission", &wgs84_, wkbUnknown, options);
    CSLDestroy(options);
    check(l != nullptr, std::string("cannot create layer ") + name);
    add_field(l, "name", OFTString);
    add_field(l, "role", OFTString);
    if (kml_) {
      add_field(l, "altitudeMode", OFTString);
    } else {
      add_field(l, "index", OFTInteger);
      add_field(l, "item", OFTInteger);
      add_field(l, "arrival_s", OFTReal);
      add_field(l, "origin_lat_deg", OFTReal);
      add_field(l, "origin_lon_deg", OFTReal);
      add_field(l, "origin_alt_m", OFTReal);
      add_field(l, "altitude_frame", OFTString);
      add_field(l, "altitude_mode", OFTString);
      add_field(l, "above_ground_m", OFTReal);
      geojson_layer_ = l;
    }
    return l;
  }

  // Hands the feature's geometry to OGR and writes it.
  void add(OGRLayer* l, OGRGeometry& g, const std::string& name, const std::string& role,
           const std::function<void(OGRFeature&)>& fields = {}) {
    std::unique_ptr<OGRFeature, void (*)(OGRFeature*)> f(OGRFeature::CreateFeature(l->GetLayerDefn()),
                                                         OGRFeature::DestroyFeature);
    f->SetField("name", name.c_str());
    f->SetField("role", role.c_str());
    if (kml_) f->SetField("altitudeMode", g.Is3D() ? "absolute" : "clampToGround");
    if (fields) fields(*f);
    check(f->SetGeometry(&g) == OGRERR_NONE, "cannot set a geometry");
    check(l->CreateFeature(f.get()) == OGRERR_NONE, "cannot write feature " + name);
  }

  bool kml() const { return kml_; }

  // Flushes and closes; a write error at close is reported.
  void close() {
    CPLErrorReset();
    ds_.reset();
    check(CPLGetLastErrorType() < CE_Failure, "cannot finish the file");
  }

 private:
  static void add_field(OGRLayer* l, const char* name, OGRFieldType type) {
    OGRFieldDefn defn(name, type);
    check(l->CreateField(&defn) == OGRERR_NONE, std::string("cannot create field ") + name);
  }

  bool kml_;
  std::unique_ptr<GDALDataset, DatasetCloser> ds_;
  OGRSpatialReference wgs84_;
  OGRLayer* geojson_layer_ = nullptr;
};

// Which frame the coordinates' z is in (always AMSL here) and how the
// mission files state the heights.
const char* altitude_mode_name(int mode) {
  switch (mode) {
    case qgc::altitude_absolute:
      return "amsl";
    case qgc::altitude_above_terrain:
      return "above_terrain";
    default:
      return "relative_to_home";
  }
}

void write(const MissionGis& gis, const char* driver, const char* path) {
  Writer w(driver, path);
  const auto heights = [&](OGRFeature& f) {
    f.SetField("altitude_frame", "amsl");
    f.SetField("altitude_mode", altitude_mode_name(gis.altitude_mode));
  };
  {
    // A multi-part area as one MultiPolygon feature (read back as the same area).
    OGRPolygon area = polygon_of(gis.area);
    if (gis.more_parts.empty()) {
      w.add(w.layer("area"), area, "search area", "area");
    } else {
      OGRMultiPolygon parts;
      parts.addGeometry(&area);
      for (const auto& rings : gis.more_parts) {
        OGRPolygon part = polygon_of(rings);
        parts.addGeometry(&part);
      }
      w.add(w.layer("area"), parts, "search area", "area");
    }
  }
  OGRLayer* zones = w.layer("no_fly");
  for (std::size_t i = 0; i < gis.no_fly.size(); ++i) {
    OGRPolygon zone = polygon_of({gis.no_fly[i]});
    w.add(zones, zone, "no-fly zone " + std::to_string(i + 1), "no_fly");
  }
  {
    OGRLineString line;
    for (const GeoPoint& p : gis.path) line.addPoint(p.lon_deg, p.lat_deg, p.alt_m);
    w.add(w.layer("path"), line, "flight path", "path", [&](OGRFeature& f) {
      if (w.kml()) return;
      f.SetField("origin_lat_deg", gis.origin.lat_deg);
      f.SetField("origin_lon_deg", gis.origin.lon_deg);
      f.SetField("origin_alt_m", gis.origin.alt_m);
      heights(f);
    });
  }
  if (!w.kml()) {
    OGRLayer* points = w.layer("waypoints");
    for (const MissionGis::Waypoint& p : gis.waypoints) {
      OGRPoint point(p.at.lon_deg, p.at.lat_deg, p.at.alt_m);
      w.add(points, point, "waypoint " + std::to_string(p.index), "waypoint", [&](OGRFeature& f) {
        f.SetField("index", p.index);
        f.SetField("item", p.item);
        f.SetField("arrival_s", p.arrival_s);
        heights(f);
        if (!std::isnan(p.above_ground_m)) f.SetField("above_ground_m", p.above_ground_m);
      });
    }
  }
  w.close();
}

}  // namespace

}  // namespace sarbench

// Renders the file into `text`: 0, or 1 with `error` set. GDAL writes to
// a /vsimem file (the drivers choose by extension: LIBKML makes a
// directory of a name without .kml), taken back and freed here.
extern "C" __attribute__((visibility("default"))) int sarbench_gis_render_mission(const sarbench::MissionGis* gis,
                                                                                   const char* driver,
                                                                                   std::string* text,
                                                                                   std::string* error) {
  static std::atomic<unsigned> counter{0};
  const std::string path = "/vsimem/sarbench_mission_" + std::to_string(counter++) +
                           (std::string(driver) == "KML" ? ".kml" : ".geojson");
  try {
    static std::once_flag registered;
    std::call_once(registered, [] { GDALAllRegister(); });
    CPLPushErrorHandler(CPLQuietErrorHandler);  // errors come back as one line, not on stderr
    struct Pop {
      ~Pop() { CPLPopErrorHandler(); }
    } pop;
    sarbench::write(*gis, driver, path.c_str());
    vsi_l_offset size = 0;
    GByte* bytes = VSIGetMemFileBuffer(path.c_str(), &size, /*bUnlinkAndSeize=*/FALSE);
    if (!bytes) throw std::runtime_error("GDAL left no file in memory");
    text->assign(reinterpret_cast<const char*>(bytes), static_cast<std::size_t>(size));
    VSIUnlink(path.c_str());
    return 0;
  } catch (const std::exception& e) {
    VSIUnlink(path.c_str());
    *error = e.what();
    return 1;
  }
}
