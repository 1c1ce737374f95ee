"""The route: GNSS fixes to metres in the ego frame, the route points and the command they imply, and the
GNSS receiver that gives the fixes (paper Sec. III-A3, Eq. 10-12, Algorithm 1; notebook 02).

- [ipclab.route.geodesy][]: latitude and longitude to local metres and back (Eq. 10-11 as the paper
  writes them, and exactly on the WGS-84 ellipsoid), the ego-frame rotation (Eq. 12), the one angle wrap;
- [ipclab.route.route_points][]: the next two route points rp1, rp2 in the ego frame, the command of
  Algorithm 1 (straight, left, right), and the route tracker every driver shares;
- [ipclab.route.gnss][]: a u-blox ZED-F9P at its datasheet accuracy per correction mode.

```python
from ipclab.route import CAMPUS_ORIGIN, gnss_to_local

x, y = gnss_to_local(34.7019, 137.4087, *CAMPUS_ORIGIN, heading=0.0)  # (0.0, 111.133) m
```
"""

from ipclab._lazy import lazy_face

# name -> the module of this package that defines it (loaded on first use, PEP 562)
__getattr__, __dir__, __all__ = lazy_face(__name__, {
    "CAMPUS_ORIGIN": "geodesy", "CE": "geodesy", "CM": "geodesy", "direction_to_heading": "geodesy",
    "east_north_to_ego": "geodesy", "gnss_to_local": "geodesy", "local_to_gnss": "geodesy",
    "wrap_angle": "geodesy",
    "GNSS_MODES": "gnss", "GnssReceiver": "gnss",
    "COMMAND_LEFT": "route_points", "COMMAND_NAMES": "route_points", "COMMAND_RIGHT": "route_points",
    "NEAR": "route_points", "polyline_poses": "route_points", "REACH_RADIUS": "route_points",
    "route_command": "route_points", "route_commands": "route_points", "route_from_polyline": "route_points",
    "ROUTE_SPACING": "route_points", "RouteFollowing": "route_points", "RouteTracker": "route_points",
})
