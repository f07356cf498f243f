"""The external traction controller (examples/traction_control/) in closed loop with GearBearing.

Plant used for every prediction below (per motor, GearBearing = one motor on one wheelset):
M·dv/dt = T·i/r − R(v), M = m_eq + m_r, m_r = J/r² = 513.2 kg (the rotating parts at the tread,
DriveLine defaults from resources/GearBearing/parameters.json), i/r = 6.496 N per N·m. To keep
the 200 → 300 km/h run short, vehicle.equivalent_mass is a quarter of its default (3313 kg
instead of 13252 kg: a train with four times the power per tonne; Davis resistance scales with
it, so the specific resistance is unchanged) and the command ramps at 0.5 m/s² (55.6 s), which
needs about 370 N·m, half of the 739 N·m power limit at 300 km/h. Communication step 1 ms.
"""

from __future__ import annotations

import math
import sys

import numpy as np
import pytest

from conftest import ROOT, CapturingLogger

sys.path.insert(0, str(ROOT / "examples" / "traction_control"))
from traction_control import (  # noqa: E402
    KMH,
    CoSimulation,
    ControllerError,
    ControllerParameters,
    DriveLine,
    LowAdhesionSection,
    TractionController,
    ramp,
)

DRIVE_LINE = DriveLine()
EQUIVALENT_MASS = 13252.0 / 4.0  # kg: a quarter of GearBearing's default vehicle.equivalent_mass
MASS = EQUIVALENT_MASS + DRIVE_LINE.rotating_mass()  # kg, M of the speed loop
STEP = 1e-3  # s, communication step
V200, V300 = 200.0 * KMH, 300.0 * KMH
RAMP = 0.5  # m/s^2
HOLD = 2.0  # s at 200 km/h before the ramp
MU_LOW = 0.03  # friction coefficient of the low-adhesion section
SECTION = LowAdhesionSection(100.0, 210.0, MU_LOW)  # m: about 1.75 s to 3.6 s at 57-61 m/s


def parameters(**kw) -> ControllerParameters:
    return ControllerParameters(mass_per_motor=MASS, **kw)


def simulate(gear_bearing_fmu, logger, controller, stop, command, sections=()):
    sim = CoSimulation(gear_bearing_fmu, controller, start_speed=V200, step=STEP,
                       parameters={"vehicle.equivalent_mass": EQUIVALENT_MASS},
                       sections=sections, callbacks=logger.callbacks)
    history = sim.run(stop, command)
    assert logger.errors() == []
    return history


# ---------------------------------------------------------------- controller alone


def test_km_per_h_conversion():
    """Oracle: the definition 1 km/h = 1000 m / 3600 s."""
    assert 300.0 * KMH == pytest.approx(83.3333333333, rel=1e-12)


def test_speed_gains_place_a_double_pole_at_minus_bandwidth():
    """Oracle: the roots of M s² + (i/r) K_p s + (i/r) K_i (numpy.roots, a second method) are
    both −ω_n; 1e-6 relative: a double root is found to ~sqrt(machine epsilon)."""
    p = parameters()
    kp, ki = p.speed_gains()
    k = DRIVE_LINE.force_per_torque()
    roots = np.roots([MASS, k * kp, k * ki])
    assert np.allclose(roots, -p.speed_bandwidth, rtol=1e-6)


def test_power_limit_is_p_over_omega_above_the_corner():
    """Oracle: T = P/ω. At 300 km/h the rotor turns at v·i/r = 541.3 rad/s, so 400 kW allow
    739.0 N·m; at 100 rad/s the torque limit 1850 N·m binds."""
    c = TractionController(parameters())
    w300 = V300 * DRIVE_LINE.gear_ratio / DRIVE_LINE.wheel_radius
    assert c.torque_limit(np.array([w300]))[0] == pytest.approx(4e5 / w300, rel=1e-12)
    assert 4e5 / w300 == pytest.approx(739.0, abs=0.5)
    assert c.torque_limit(np.array([100.0]))[0] == 1850.0


def test_ramp_error_on_a_point_mass_matches_the_closed_form():
    """Oracle: closed form. With both poles at −ω_n the error of a ramp of slope a is
    e(t) = a·t·e^(−ω_n t), peak a/(e·ω_n) = 0.0920 m/s at t = 1/ω_n, for a pure mass plant
    integrated here with h = 1 ms (semi-implicit Euler). Tolerance 1 %: the sampling delay of
    one step shifts the poles by about ω_n·h = 0.2 %."""
    c = TractionController(parameters(anti_slip=False, max_power=1e9))
    k = DRIVE_LINE.force_per_torque()
    v, errors = 0.0, []
    command = ramp(0.0, 10.0, RAMP)
    for n in range(4000):
        t = n * STEP
        torque = c.step(STEP, command(t), v, [100.0], [0.0])[0]
        errors.append(command(t) - v)
        v += k * torque / MASS * STEP
    predicted = RAMP / (math.e * c.p.speed_bandwidth)
    assert max(errors) == pytest.approx(predicted, rel=0.01)


def test_a_bad_parameter_is_named_in_the_error():
    with pytest.raises(ControllerError, match=r"mass_per_motor = -1.0 kg is invalid: expected a positive mass"):
        ControllerParameters(mass_per_motor=-1.0).validated()
    with pytest.raises(ControllerError, match=r"creepage_threshold = 0"):
        TractionController(parameters(creepage_threshold=0.0))


# ---------------------------------------------------------------- closed loop with GearBearing


@pytest.fixture(scope="module")
def ramp_run(gear_bearing_fmu):
    logger = CapturingLogger()
    stop = HOLD + (V300 - V200) / RAMP + 3.0
    return simulate(gear_bearing_fmu, logger, TractionController(parameters()), stop,
                    ramp(V200, V300, RAMP, hold=HOLD))


def test_speed_follows_the_200_to_300_kmh_ramp(ramp_run):
    """Oracle: the closed form of the error of a type-2 loop with a double pole at −ω_n
    (ω_n = 2 rad/s): a ramp of a = 0.5 m/s² gives a peak error a/(e·ω_n) = 0.092 m/s after its
    start and the opposite after its end. The other error sources are far smaller: the Davis
    resistance rises at dR/dv·a ≈ 4.4 N/s (steady error ḋ/(M ω_n²) = 3e-4 m/s), its step at
    t = 0 (217 N) gives (R/M)/(e ω_n) = 0.010 m/s and has decayed when the ramp starts.
    Tolerance 15 % on the peak: the mesh and coupling dynamics and sampling are not in the
    second-order prediction (measured: 1.4 %)."""
    h = ramp_run
    t, e = h["time"], h["speed_command"] - h["vehicle_speed"]
    predicted = RAMP / (math.e * 2.0)
    on_ramp = t >= HOLD
    peak = np.max(np.abs(e[on_ramp]))
    print(f"peak speed error {peak:.4f} m/s vs predicted {predicted:.4f} m/s; final {e[-1]:.5f}")
    assert peak == pytest.approx(predicted, rel=0.15)
    assert np.max(np.abs(e)) <= 1.15 * predicted
    assert h["vehicle_speed"][-1] == pytest.approx(V300, abs=0.01)  # a·t·e^(−ω t) at 3 s: 0.004 m/s
    # Limits held, limiter idle on dry rail (μ = 0.3, creepage far below 1 %).
    power = h["torque_1"] * h["motor_speed_1"]
    assert np.all(power <= 4e5 * (1 + 1e-12)) and np.all(h["torque_1"] <= 1850.0)
    assert not np.any(h["limiting_1"] > 0)


@pytest.fixture(scope="module")
def low_adhesion_runs(gear_bearing_fmu):
    """Command 300 km/h from 200 km/h: full (power-limited) torque demanded throughout."""
    runs = {}
    for limiter in (True, False):
        runs[limiter] = simulate(gear_bearing_fmu, CapturingLogger(),
                                 TractionController(parameters(anti_slip=limiter)), 6.0,
                                 lambda t: V300, sections=[SECTION])
    return runs


def _section(h):
    low = h["mu"] < 0.1
    first = int(np.argmax(low))
    last = len(low) - 1 - int(np.argmax(low[::-1]))
    return first, last


def test_low_adhesion_section_triggers_the_limiter(low_adhesion_runs):
    """μ = 0.03 over 100-210 m while the command asks for the power-limited torque (~1050 N·m,
    6.8 kN at the tread, against μN = 4.14 kN).
    Oracles: (1) the slip bound of the slip PI: s ≤ ξ*·v + margin/K_ps + ΔF/(m_r·e·ω_s), the
    threshold plus the idle margin plus the closed-form peak error of a double pole at −ω_s
    for a step of excess force ΔF = T·i/r − μN; (2) the limiter regulates to its threshold:
    mean slip over the second half of the section within 5 % of ξ*·v; (3) the torque it
    settles at is the adhesion limit plus the rotating parts' inertia, (μN + m_r·dv/dt)·r/i,
    within 3 % (the normal force fluctuates by about 1 %); (4) the creep force equals μN
    (Shen-Hedrick-Elkins saturation is exactly 1 for β ≥ 3; here β ≈ 25) within 1 %."""
    h = low_adhesion_runs[True]
    p = parameters()
    first, last = _section(h)
    before, inside = slice(first - 300, first), slice(first, last)
    half = slice((first + last) // 2, last)
    t, v, s, torque = h["time"], h["vehicle_speed"], h["slip_velocity_1"], h["torque_1"]
    # Before the section: full power-limited torque, limiter idle.
    limit = 4e5 / h["motor_speed_1"][before]
    assert np.allclose(torque[before], limit, rtol=1e-9)
    assert not np.any(h["limiting_1"][before] > 0)
    # Inside: torque reduced, slip bounded.
    assert np.any(h["limiting_1"][inside] > 0)
    normal = np.mean(h["normal_force"][inside])
    kps, _ = p.slip_gains()
    excess = np.max(torque[before]) * DRIVE_LINE.force_per_torque() - MU_LOW * normal
    bound = (p.creepage_threshold * np.max(v[inside]) + p.ceiling_margin * p.max_torque / kps
             + excess / (DRIVE_LINE.rotating_mass() * math.e * p.slip_bandwidth))
    print(f"max slip in section {np.max(s[inside]):.3f} m/s, bound {bound:.3f} m/s")
    assert np.max(s[inside]) <= bound
    threshold = p.creepage_threshold * np.mean(v[half])
    print(f"mean slip {np.mean(s[half]):.4f} vs threshold {threshold:.4f} m/s")
    assert np.mean(s[half]) == pytest.approx(threshold, rel=0.05)
    acceleration = (v[last] - v[(first + last) // 2]) / (t[last] - t[(first + last) // 2])
    settled = (MU_LOW * normal + DRIVE_LINE.rotating_mass() * acceleration) / DRIVE_LINE.force_per_torque()
    print(f"torque in section {np.mean(torque[half]):.1f} vs (muN + m_r dv/dt) r/i = {settled:.1f} N.m")
    assert np.mean(torque[half]) == pytest.approx(settled, rel=0.03)
    assert np.mean(h["tractive_force"][half]) == pytest.approx(MU_LOW * normal, rel=0.01)
    # Recovery: gradual (ceiling rises at most max_torque/recovery_time), complete 0.5 s after.
    after = slice(last, last + 500)
    rise = np.diff(torque[last - 1:last + 500]) / STEP
    assert np.max(rise) <= p.max_torque / p.recovery_time * (1 + 1e-9)
    end = last + 500
    assert torque[end] == pytest.approx(4e5 / h["motor_speed_1"][end], rel=1e-9)
    assert not np.any(h["limiting_1"][end:] > 0)
    assert np.max(np.abs(s[end:])) < 0.1  # back on the creep curve's linear part (~0.02 m/s)
    assert np.all(np.isfinite(torque[after]))


def test_without_the_limiter_the_slip_grows(low_adhesion_runs):
    """Same section, limiter off: the wheelset spins up. Oracle: the wheelset's angular
    momentum balance, Δs = ∫(T·i/r − μN)/m_r dt − Δv over the section, from the applied torque
    and the measured normal force. Tolerance 3 %: N's fluctuation (1 %) and the coupling's
    torsion are outside this rigid-drive balance (measured: 0.04 %)."""
    h = low_adhesion_runs[False]
    first, last = _section(h)
    s, v = h["slip_velocity_1"], h["vehicle_speed"]
    normal = np.mean(h["normal_force"][first:last])
    impulse = np.sum(h["torque_1"][first:last] * DRIVE_LINE.force_per_torque() - MU_LOW * normal) * STEP
    predicted = impulse / DRIVE_LINE.rotating_mass() - (v[last] - v[first])
    grown = s[last] - s[first]
    print(f"slip growth without limiter {grown:.3f} m/s vs momentum balance {predicted:.3f} m/s")
    assert grown == pytest.approx(predicted, rel=0.03)
    limited = np.max(low_adhesion_runs[True]["slip_velocity_1"][first:last])
    assert s[last] > 5.0 * limited  # 5.8 m/s against 0.61 m/s with the limiter
    assert np.all(np.diff(s[(first + last) // 2:last]) > -0.01)  # still growing


# ---------------------------------------------------------------- closed loop with VehicleTrack

# The whole car (resources/VehicleTrack/parameters.json): carbody 40840 kg, two bogie frames of
# 2280 kg, four wheelsets of 1901.8 kg with their drive units (motor 440, housing 350, pinion
# 25 kg): 56267.2 kg, plus the rotating parts' equivalent mass per motor. Four motors share it.
CAR_MASS = 40840.0 + 2 * 2280.0 + 4 * (1901.8 + 440.0 + 350.0 + 25.0)  # kg
VT_MASS_PER_MOTOR = CAR_MASS / 4 + DRIVE_LINE.rotating_mass()  # kg
# 0.15 m/s²: at 300 km/h the four motors' 1.6 MW give 19.2 kN, Davis takes 7.2 kN, leaving
# 12 kN for 0.2 m/s²; 0.15 keeps the demand inside the power limit over the whole ramp.
VT_RAMP = 0.15  # m/s²
VT_STEP = 2e-3  # s, communication step (the speed loop's 2 rad/s is 250× slower)
VT_HOLD = 3.0  # s at 200 km/h: the resistance step at t = 0 decays (e^(−6)) before the ramp


@pytest.fixture(scope="module")
def vehicle_track_ramp(vehicle_track_fmu):
    logger = CapturingLogger()
    controller = TractionController(ControllerParameters(mass_per_motor=VT_MASS_PER_MOTOR), motors=4)
    # Rigid track (track.model = 1): the ~17 s of this ramp on the slab track would cost minutes,
    # and the speed loop's closed-form oracle does not depend on the track's flexibility.
    sim = CoSimulation(vehicle_track_fmu, controller, start_speed=V200, step=VT_STEP,
                       parameters={"track.model": 1}, callbacks=logger.callbacks)
    stop = VT_HOLD + (V300 - V200) / VT_RAMP + 3.0
    history = sim.run(stop, ramp(V200, V300, VT_RAMP, hold=VT_HOLD))
    assert logger.errors() == []
    return history


def test_vehicle_track_follows_the_200_to_300_kmh_ramp(vehicle_track_ramp):
    """Oracle: as for GearBearing, the type-2 loop's closed-form ramp error a/(e·ω_n) with
    ω_n = 2 rad/s and a = 0.15 m/s²: 0.0276 m/s, here for the whole car with four motors on one
    speed loop (M = 56267 kg + 4 × 513 kg rotating). The resistance's rise along the ramp
    (dR/dv·a ≈ 19 N/s) adds a steady 8e-5 m/s. Tolerance 15 % on the peak, as for GearBearing."""
    h = vehicle_track_ramp
    t, e = h["time"], h["speed_command"] - h["vehicle_speed"]
    predicted = VT_RAMP / (math.e * 2.0)
    peak = np.max(np.abs(e[t >= VT_HOLD]))
    print(f"VehicleTrack: peak speed error {peak:.4f} m/s vs predicted {predicted:.4f} m/s; final {e[-1]:.5f}")
    assert peak == pytest.approx(predicted, rel=0.15)
    assert h["vehicle_speed"][-1] == pytest.approx(V300, abs=0.01)
    for k in range(1, 5):
        power = h[f"torque_{k}"] * h[f"motor_speed_{k}"]
        assert np.all(power <= 4e5 * (1 + 1e-12)) and np.all(h[f"torque_{k}"] <= 1850.0)
