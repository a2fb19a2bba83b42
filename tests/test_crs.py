"""Local metric frames: the UTM zone of a place, round trips within 1 cm."""

from __future__ import annotations

import numpy as np
import pytest

from uavugv import InputError
from uavugv.model.crs import LocalFrame, check_lonlat


@pytest.mark.parametrize(
    "lon, lat, crs",
    [
        (24.94, 60.17, "EPSG:32635"),  # Helsinki
        (-74.0, 40.7, "EPSG:32618"),  # New York
        (151.2, -33.9, "EPSG:32756"),  # Sydney: south of the equator
        (179.9, 0.0, "EPSG:32660"),
    ],
)
def test_frame_is_the_utm_zone(lon, lat, crs):
    assert LocalFrame.around(lon, lat).crs == crs


@pytest.mark.parametrize("lon, lat", [(24.94, 60.17), (-58.4, -34.6)])
def test_lonlat_metres_lonlat_within_a_centimetre(lon, lat):
    frame = LocalFrame.around(lon, lat)
    rng = np.random.default_rng(0)
    lonlat = np.column_stack(
        [lon + rng.uniform(-0.2, 0.2, 200), lat + rng.uniform(-0.2, 0.2, 200)]
    )
    xy = frame.to_metres(lonlat)
    back = frame.to_lonlat(xy)
    again = frame.to_metres(back)
    assert np.abs(again - xy).max() < 0.01
    # And the metres are metres: 0.001 degree of latitude is about 111 m.
    step = frame.to_metres([[lon, lat], [lon, lat + 0.001]])
    assert np.hypot(*(step[1] - step[0])) == pytest.approx(111.2, abs=0.5)


@pytest.mark.parametrize(
    "bad, message",
    [
        ([[0.0, 91.0]], "is not a longitude/latitude"),
        ([[181.0, 0.0]], "is not a longitude/latitude"),
        ([[float("nan"), 0.0]], "is not a longitude/latitude"),
    ],
)
def test_out_of_range_coordinates_are_one_line_errors(bad, message):
    with pytest.raises(InputError, match=message) as info:
        check_lonlat(np.asarray(bad))
    assert "\n" not in str(info.value)


def test_a_crs_that_is_not_metric_is_refused():
    with pytest.raises(InputError, match="not metric"):
        LocalFrame("EPSG:4326")
    with pytest.raises(InputError, match="unknown CRS"):
        LocalFrame("EPSG:nonsense")
