"""Part of stage 3, check: the rules of sensors that need the frames (kinds/sensors.py). A model written
in ECEF (the magnetic field, the sun, a geodetic terrain grid) hangs on an Earth frame; a radial is a
bearing from north, so its station is in one (E351)."""

from __future__ import annotations

from ..diagnostics import Note, Sink
from ..kinds import sensors
from ..resolve import model


def sensor(world: model.Model, record: model.Sensor, sink: Sink) -> None:
    kind = sensors.SENSORS[record.keyword]
    geodetic = record.grid is not None and record.grid.axes == "geodetic"
    frame = world.frame(record.frame)
    if (kind.earth or geodetic) and frame is not None and frame.ellipsoid is None:
        what = "its grid is geodetic" if geodetic else "its model is written in ECEF"
        sink.error("E351", f"{kind.called} '{record.name}' needs an Earth frame, one with 'ellipsoid wgs84': {what}; "
                   f"'{record.frame}' is not one", record.frame_span,
                   Note("attach it to the world's ECEF frame (the frame that declares 'ellipsoid wgs84')"))


def query(world: model.Model, record: model.Query, sink: Sink) -> None:
    if record.kind != "radial":
        return
    station = world.sensor(record.sensor)
    if station is not None and world.earth_of(station.frame) is None:
        sink.error("E351", f"query '{record.name}' needs the station's Earth frame: a radial is a bearing from north, and "
                   f"station '{station.name}' is on '{station.frame}', which no frame with 'ellipsoid wgs84' holds",
                   record.sensor_span, Note("put the station's frame under the ECEF frame (the one with 'ellipsoid wgs84')"))
