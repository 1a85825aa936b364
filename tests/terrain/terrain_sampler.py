"""An elevation sampler independent of sarbench: GDAL reads the raster,
pyproj places local east-north points (through ECEF, the local tangent
plane at the scenario's origin) in the raster's CRS, numpy interpolates
bilinearly between cell centres."""
import math

import numpy as np
import pyproj
from osgeo import gdal


class Sampler:
    def __init__(self, raster, origin_lat=None, origin_lon=None):
        ds = gdal.Open(str(raster))
        self.z = ds.GetRasterBand(1).ReadAsArray().astype(float)
        g = ds.GetGeoTransform()
        self.g = g
        det = g[1] * g[5] - g[2] * g[4]
        self.inv = (g[5] / det, -g[2] / det, -g[4] / det, g[1] / det)
        wkt = ds.GetProjection()
        self.to_crs = None
        if origin_lat is not None:
            self.lat0, self.lon0 = math.radians(origin_lat), math.radians(origin_lon)
            self.ecef = pyproj.Transformer.from_crs("EPSG:4979", "EPSG:4978", always_xy=True)
            self.geod = pyproj.Transformer.from_crs("EPSG:4978", "EPSG:4979", always_xy=True)
            self.o = np.array(self.ecef.transform(origin_lon, origin_lat, 0.0))
            self.to_crs = pyproj.Transformer.from_crs("EPSG:4326", pyproj.CRS.from_wkt(wkt), always_xy=True)

    def crs_xy(self, x, y):
        """Local metres (east, north of the origin, on the tangent plane) -> raster CRS."""
        if self.to_crs is None:
            return np.asarray(x, float), np.asarray(y, float)
        x, y = np.asarray(x, float), np.asarray(y, float)
        sl, cl = math.sin(self.lat0), math.cos(self.lat0)
        so, co = math.sin(self.lon0), math.cos(self.lon0)
        # ENU -> ECEF: the east and north unit vectors at the origin.
        ex = -so * x - sl * co * y
        ey = co * x - sl * so * y
        ez = cl * y
        lon, lat, _ = self.geod.transform(self.o[0] + ex, self.o[1] + ey, self.o[2] + ez)
        return self.to_crs.transform(lon, lat)

    def height(self, x, y):
        """At local metres (east, north of the origin)."""
        X, Y = self.crs_xy(x, y)
        return self.height_crs(X, Y)

    def height_lonlat(self, lon, lat):
        """At WGS84 degrees, projected straight into the raster's CRS."""
        X, Y = self.to_crs.transform(np.asarray(lon, float), np.asarray(lat, float))
        return self.height_crs(X, Y)

    def height_crs(self, X, Y):
        g = self.g
        u = self.inv[0] * (X - g[0]) + self.inv[1] * (Y - g[3])
        v = self.inv[2] * (X - g[0]) + self.inv[3] * (Y - g[3])
        c = np.clip(u - 0.5, 0, self.z.shape[1] - 1)
        r = np.clip(v - 0.5, 0, self.z.shape[0] - 1)
        c0 = np.minimum(np.floor(c).astype(int), self.z.shape[1] - 2)
        r0 = np.minimum(np.floor(r).astype(int), self.z.shape[0] - 2)
        fc, fr = c - c0, r - r0
        z = self.z
        top = z[r0, c0] * (1 - fc) + z[r0, c0 + 1] * fc
        bot = z[r0 + 1, c0] * (1 - fc) + z[r0 + 1, c0 + 1] * fc
        return top * (1 - fr) + bot * fr


def densify(points, step):
    """Points along a 3D polyline every `step` metres (horizontal), vertices included."""
    out = [points[0]]
    for a, b in zip(points[:-1], points[1:]):
        a, b = np.asarray(a, float), np.asarray(b, float)
        n = max(1, int(math.ceil(math.hypot(*(b - a)[:2]) / step)))
        for k in range(1, n + 1):
            out.append(a + (b - a) * k / n)
    return np.array(out)
