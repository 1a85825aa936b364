"""The documented footprint as a shapely polygon, for the shapely checks:
the square of side 2 * half aligned with segment a-b, swept along it and
extended half past both ends.

Vertices are snapped to a grid of 10^-digits metres: the shared long sides
of neighbouring tracks then become exactly coincident, which GEOS handles;
nearly coincident ones make it drop or invent area (5 % of a creeping
line's at worst). Snapping to micrometres moves an area by under 1e-8 of
it, to millimetres by well under 0.1 %."""
import math

from shapely.geometry import Polygon


def footprint(a, b, half, digits):
    dx, dy = b[0] - a[0], b[1] - a[1]
    length = math.hypot(dx, dy)
    ux, uy = (dx / length, dy / length) if length > 0 else (1.0, 0.0)
    nx, ny = -uy, ux
    p = (a[0] - half * ux, a[1] - half * uy)
    q = (b[0] + half * ux, b[1] + half * uy)
    snap = lambda x: round(x, digits)
    return Polygon([(snap(p[0] - half * nx), snap(p[1] - half * ny)), (snap(q[0] - half * nx), snap(q[1] - half * ny)),
                    (snap(q[0] + half * nx), snap(q[1] + half * ny)), (snap(p[0] + half * nx), snap(p[1] + half * ny))])
