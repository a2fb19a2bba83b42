"""Putting metric scenarios on the map: a local metric frame for
longitude/latitude data.

A :class:`LocalFrame` is the UTM zone around a place (``EPSG:326zz``
north of the equator, ``EPSG:327zz`` south), where distances in metres are
true to about 1 part in 2,500 within the zone; scenarios read from GeoJSON
or OpenStreetMap are planned in it, and plans are written back to
longitude and latitude through it. It needs pyproj (the ``geo`` extra),
loaded only when a frame is used.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError


def _pyproj():
    try:
        import pyproj
    except ImportError:
        raise InputError(
            "maps need pyproj: pip install 'uavugv[geo]'"
        ) from None
    return pyproj


@dataclass(frozen=True)
class LocalFrame:
    """A metric CRS and its transforms to and from WGS84 lon/lat.

    Parameters
    ----------
    crs
        The metric CRS, as pyproj reads it (``"EPSG:32635"``).
    """

    crs: str
    _forward: object = field(default=None, repr=False, compare=False)
    _inverse: object = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        pyproj = _pyproj()
        try:
            target = pyproj.CRS.from_user_input(self.crs)
        except pyproj.exceptions.CRSError:
            raise InputError(
                f"unknown CRS {self.crs!r}: give e.g. 'EPSG:32635'"
            ) from None
        if not target.is_projected:
            raise InputError(
                f"CRS {self.crs!r} is not metric: give a projected CRS"
            )
        make = pyproj.Transformer.from_crs
        object.__setattr__(
            self, "_forward", make("EPSG:4326", target, always_xy=True)
        )
        object.__setattr__(
            self, "_inverse", make(target, "EPSG:4326", always_xy=True)
        )

    @staticmethod
    def around(lon: float, lat: float) -> LocalFrame:
        """The UTM zone of (``lon``, ``lat``)."""
        check_lonlat(np.array([[lon, lat]]))
        zone = min(int((lon + 180) // 6) + 1, 60)
        return LocalFrame(f"EPSG:{32600 + zone if lat >= 0 else 32700 + zone}")

    def to_metres(self, lonlat) -> np.ndarray:
        """(n, 2) lon/lat -> (n, 2) metres in this frame."""
        lonlat = np.asarray(lonlat, dtype=float).reshape(-1, 2)
        x, y = self._forward.transform(lonlat[:, 0], lonlat[:, 1])
        return np.column_stack([x, y])

    def to_lonlat(self, xy) -> np.ndarray:
        """(n, 2) metres in this frame -> (n, 2) lon/lat."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        lon, lat = self._inverse.transform(xy[:, 0], xy[:, 1])
        return np.column_stack([lon, lat])


def check_lonlat(lonlat: np.ndarray, where: str = "coordinates") -> None:
    """One-line error for coordinates that are no longitude/latitude."""
    bad = ~np.isfinite(lonlat).all(axis=1)
    bad |= np.abs(lonlat[:, 1]) > 90
    bad |= np.abs(lonlat[:, 0]) > 180
    if bad.any():
        lon, lat = lonlat[int(np.flatnonzero(bad)[0])]
        raise InputError(
            f"{where}: [{lon}, {lat}] is not a longitude/latitude "
            "(|lon| <= 180, |lat| <= 90): GeoJSON gives [lon, lat] in WGS84"
        )
