"""The shipped VehicleTrack FMU on its default flexible slab track (issue 5) through fmpy:
validation, 2 s at 350 km/h on the FMU's own generated irregularity with every output finite,
and FMU state save/restore continuing bit-identically across a window shift."""

from __future__ import annotations

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import Unpacked, outputs, run, run_from_serialized

SPEED_350_KMH = 350.0 / 3.6  # m/s
SPECTRUM = 2  # irregularity.source = spectrum (IrregularitySource enumeration of the XML)
SLAB = 2  # track.model = slab (TrackModel enumeration), the XML default
MOTORS = [f"motor{k}.torque" for k in range(1, 5)]
RAILS = [f"track{k}.{side}.rail_displacement" for k in range(1, 5) for side in ("left", "right")]


@pytest.fixture(scope="module")
def vehicle_track(vehicle_track_fmu, tmp_path_factory) -> Unpacked:
    from fmpy import extract

    d = tmp_path_factory.mktemp("slab_track")
    return Unpacked(vehicle_track_fmu, extract(vehicle_track_fmu, str(d)))


def test_fmpy_validation_is_clean_and_slab_is_the_default(vehicle_track_fmu):
    """Oracle: fmpy's validator; the XML's start value of track.model is slab."""
    from fmpy import read_model_description

    assert validate_fmu(vehicle_track_fmu) == []
    md = read_model_description(vehicle_track_fmu)
    start = {v.name: v.start for v in md.modelVariables}
    assert int(start["track.model"]) == SLAB


def test_two_seconds_at_350_km_h_on_irregular_slab_track_keep_every_output_finite(
    vehicle_track_fmu, vehicle_track
):
    """simulate_fmu, 2 s at 350 km/h (prescribed), 1 kN m per motor, TB/T 3352 irregularity
    (irregularity.source = spectrum), default slab track. Every output is finite, the rails
    deflect under the wheels (0.3-1.5 mm on average, the static value is 0.77 mm) and the
    window has moved (the leading wheelset's slab acceleration is not identically 0)."""
    names = outputs(vehicle_track)
    start_values = {m: 1000.0 for m in MOTORS}
    start_values.update({"vehicle.speed_start": SPEED_350_KMH, "irregularity.source": SPECTRUM})
    result = simulate_fmu(
        vehicle_track_fmu,
        fmi_type="CoSimulation",
        stop_time=2.0,
        output_interval=2e-3,
        start_values=start_values,
        output=names,
    )
    assert result["time"][-1] == pytest.approx(2.0)
    bad = [n for n in names if not np.all(np.isfinite(result[n]))]
    assert bad == []
    for r in RAILS:
        mean = result[r].mean()
        assert 3e-4 < mean < 1.5e-3, (r, mean)
    assert np.all(result["track.fastener_force_max"] > 0.0)
    assert np.std(result["slab.acc_z"]) > 0.0
    assert result["vehicle.distance"][-1] == pytest.approx(2.0 * SPEED_350_KMH, rel=1e-9)
    print(
        f"rail under wheelset 1 left: mean {result[RAILS[0]].mean() * 1e3:.3f} mm, "
        f"max fastener force {result['track.fastener_force_max'].max():.0f} N, "
        f"slab acc RMS {np.std(result['slab.acc_z']):.3f} m/s2"
    )


def test_fmu_state_restore_continues_bit_identically_across_a_window_shift(vehicle_track, logger):
    """Oracle: determinism. The state taken at t = 20 ms, restored with fmi2SetFMUstate and
    run again over 20 ms (the window's first shift falls at ~26 ms at 350 km/h) and through a
    serialized copy in a fresh instance, gives bit-identical outputs (np.array_equal)."""
    s = vehicle_track.slave("original")
    s.instantiate(callbacks=logger.callbacks)
    s.setInteger([vehicle_track.vr["irregularity.source"]], [SPECTRUM])
    s.setReal([vehicle_track.vr["vehicle.speed_start"]], [SPEED_350_KMH])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    run(s, vehicle_track, 0.0, 20, 1e-3)
    state = s.getFMUstate()
    data = s.serializeFMUstate(state)
    first = run(s, vehicle_track, 0.02, 20, 1e-3)
    s.setFMUstate(state)
    s.freeFMUstate(state)
    again = run(s, vehicle_track, 0.02, 20, 1e-3)
    s.freeInstance()
    assert np.array_equal(first, again)

    third = run_from_serialized(vehicle_track, logger, data, 0.02, 20, 1e-3)
    assert logger.errors() == []
    assert np.array_equal(first, third)


def test_invalid_track_parameter_is_an_error_naming_it(vehicle_track, logger):
    """track.window.support_count = 96 (not a power of two) is refused at initialization with
    fmi2Error and a message naming the variable."""
    from fmpy.fmi1 import FMICallException

    s = vehicle_track.slave("bad")
    s.instantiate(callbacks=logger.callbacks)
    s.setInteger([vehicle_track.vr["track.window.support_count"]], [96])
    s.setupExperiment(startTime=0.0)
    with pytest.raises(FMICallException):
        s.enterInitializationMode()
        s.exitInitializationMode()
    s.freeInstance()
    assert any("track.window.support_count" in m for m in logger.errors()), logger.errors()
