"""Tests of vtcd_studies: the irregularity generator, the traction characteristic, the Dask sweep and
each study on a shortened case (GearBearing FMU built by scripts/test.sh)."""

from __future__ import annotations

import csv
import math
import pathlib

import numpy as np
import pytest
from scipy.signal import welch

from vtcd_studies import irregularity as irr
from vtcd_studies.model import KMH_TO_MS, Case, TractionCharacteristic, fmu_constants
from vtcd_studies.report import write_report
from vtcd_studies.studies import StudyConfig, cases_for, make_studies
from vtcd_studies.sweep import Store, run_sweep


def octave_errors_db(spectrum: str, component: str, seed: int = 3) -> list[float]:
    """Welch PSD of a generated component over the target PSD, averaged per octave from 1/120 to 1 1/m, in dB."""
    track = irr.TrackIrregularity(irr.IrregularitySpec(spectrum=spectrum, seed=seed))
    f, p = welch(track.components[component], fs=1.0 / track.spec.ds, nperseg=8192)
    edges = (1 / 120) * 2.0 ** np.arange(0, 7)  # six whole octaves inside the band: 1/120 ... 0.53 1/m
    out = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        m = (f >= lo) & (f < hi)
        out.append(10 * np.log10(p[m].mean() / irr.psd_f(spectrum, component, f[m]).mean()))
    return out


@pytest.mark.parametrize("spectrum", ["german_low", "german_high", "tbt3352"])
@pytest.mark.parametrize("component", irr.COMPONENTS)
def test_irregularity_psd_matches_target_per_octave(spectrum, component):
    """Oracle: the target spectra of MODEL.md §6 (German high-speed, TB/T 3352-2014). A Welch estimate
    (8192-point Hann segments of 410 m over the 3277 m period) of the generated series, averaged per
    octave, is within ±1 dB of the target averaged over the same bins (the brief's tolerance; the
    amplitudes are exact, so what is left is the Welch window's leakage and the random phases'
    segment-to-segment scatter: measured at most 0.6 dB)."""
    errors = octave_errors_db(spectrum, component)
    assert max(abs(e) for e in errors) < 1.0, errors


def test_irregularity_variance_is_the_integral_of_the_psd():
    """Oracle: Parseval. The series' variance equals Σ a_k²/2 = Σ S_f(f_k)·Δf exactly (1e-9), and that is the
    integral of S_f over the bins the components stand for, [f_first − Δf/2, f_last + Δf/2] (trapezoid on a
    1e5-point log grid), to 0.1 % (midpoint-rule error of Δf = 3e-4 1/m on this smooth spectrum). Taking the
    nominal band [1/120, 1] instead misses half a bin at the steep low-frequency edge: 0.7 % here."""
    track = irr.TrackIrregularity(irr.IrregularitySpec(spectrum="german_low", seed=7))
    df = 1.0 / track.length
    k = np.arange(track.n // 2 + 1)
    f = k * df
    band = (f >= 1 / 120) & (f <= 1.0)
    expected_sum = np.sum(irr.psd_f("german_low", "vertical", f[band]) * df)
    variance = np.mean(track.components["vertical"] ** 2)
    assert variance == pytest.approx(expected_sum, rel=1e-9)
    grid = np.geomspace(f[band][0] - df / 2, f[band][-1] + df / 2, 100_000)
    integral = np.trapezoid(irr.psd_f("german_low", "vertical", grid), grid)
    assert variance == pytest.approx(integral, rel=1e-3)


def test_rails_recombine_into_the_components():
    """Oracle: the definitions in irregularity's doc: z_v = (z_L+z_R)/2, θ_c = (z_L−z_R)/(2b),
    y_a = (y_L+y_R)/2, g = y_R − y_L (exact up to rounding, 1e-15 m); the same seed gives the same track,
    another seed another; cross_level=False gives both rails the vertical profile."""
    track = irr.TrackIrregularity(irr.IrregularitySpec(seed=11))
    s = np.linspace(0.0, 500.0, 2001)
    r = track.rails(s)
    b = irr.HALF_CONTACT_DISTANCE
    assert np.allclose((r["left.vertical"] + r["right.vertical"]) / 2, track.component("vertical", s), atol=1e-15)
    assert np.allclose(
        (r["left.vertical"] - r["right.vertical"]) / (2 * b), track.component("cross_level", s), atol=1e-15
    )
    assert np.allclose((r["left.lateral"] + r["right.lateral"]) / 2, track.component("alignment", s), atol=1e-15)
    assert np.allclose(r["right.lateral"] - r["left.lateral"], track.component("gauge", s), atol=1e-15)
    again = irr.TrackIrregularity(irr.IrregularitySpec(seed=11)).rails(s)
    other = irr.TrackIrregularity(irr.IrregularitySpec(seed=12)).rails(s)
    assert np.array_equal(again["left.vertical"], r["left.vertical"])
    assert not np.allclose(other["left.vertical"], r["left.vertical"])
    flat = track.rails(s, cross_level=False)
    assert np.array_equal(flat["left.vertical"], flat["right.vertical"])


def test_irregularity_interpolation_between_grid_points():
    """Oracle: the series evaluated directly, Σ a_k cos(2π f_k s + φ_k), is what the FFT grid holds; between
    grid points linear interpolation of a 1 m wavelength at ds = 0.05 m errs by at most (π·ds/λ)²/2 = 1.2 %
    of the amplitude, so the interpolated total is within 2 % of the RMS of the direct sum."""
    spec = irr.IrregularitySpec(seed=5, length=204.8, ds=0.05)
    track = irr.TrackIrregularity(spec)
    # direct sum at off-grid points, rebuilding amplitudes and phases from the FFT of the grid
    spectrum = np.fft.rfft(track.components["vertical"])
    df = 1.0 / track.length
    f = np.arange(spectrum.size) * df
    a = 2 * np.abs(spectrum) / track.n
    phi = np.angle(spectrum)
    s = np.linspace(3.0, 150.0, 997) + 0.0123
    direct = np.sum(a[None, :] * np.cos(2 * np.pi * f[None, :] * s[:, None] + phi[None, :]), axis=1)
    interpolated = track.component("vertical", s)
    assert np.sqrt(np.mean((interpolated - direct) ** 2)) < 0.02 * np.sqrt(np.mean(direct**2))


def test_irregularity_errors_name_the_parameter():
    """Bad arguments are errors whose message names the field, its value and what was expected."""
    with pytest.raises(irr.IrregularityError, match="spectrum = 'nope'"):
        irr.TrackIrregularity(irr.IrregularitySpec(spectrum="nope"))
    with pytest.raises(irr.IrregularityError, match="ds = 0.5 m"):
        irr.TrackIrregularity(irr.IrregularitySpec(ds=0.5))


def test_unit_conversions():
    """Oracle: 300 km/h = 300/3.6 = 83.333 m/s; TB/T 3352 at f = 0.1 1/m (segment 3 of vertical) is
    A/fⁿ = 1.9784e-2/0.1^1.3643 mm²/(1/m) = 0.4576 mm² → 4.576e-7 m²; German S_f = 2π·S_Ω(2πf)."""
    assert 300 * KMH_TO_MS == pytest.approx(83.3333333, rel=1e-8)
    assert irr.tbt3352_psd("vertical", np.array([0.1]))[0] == pytest.approx(1.9784e-2 / 0.1**1.3643 * 1e-6, rel=1e-12)
    omega = 2 * math.pi * 0.05
    a_v = 4.032e-7
    s_omega = a_v * 0.8246**2 / ((omega**2 + 0.0206**2) * (omega**2 + 0.8246**2))
    assert irr.psd_f("german_low", "vertical", np.array([0.05]))[0] == pytest.approx(2 * math.pi * s_omega, rel=1e-12)


def test_traction_characteristic_constant_torque_then_constant_power():
    """Oracle: the definition (constant torque below the corner speed, P = T·ω_m above it, ω_m = i·v/r0):
    T(50) = T(120) = P/ω_m(120 km/h) and T(300)·ω_m(300) = 400 kW to rounding."""
    tc = TractionCharacteristic()
    ratio, r0 = 81 / 29, 0.43
    t120 = tc.torque(120, ratio, r0)
    assert tc.torque(50, ratio, r0) == t120
    assert t120 == pytest.approx(400e3 / (ratio * 120 / 3.6 / r0), rel=1e-12)
    assert tc.torque(300, ratio, r0) * ratio * 300 / 3.6 / r0 == pytest.approx(400e3, rel=1e-12)


# ---- studies on a shortened case, through Dask -------------------------------------------------

SHORT = dict(speeds_kmh=(100.0, 300.0), history_speeds_kmh=(100.0, 300.0), stop=0.5, settle=0.15, seeds=(1, 2))


@pytest.fixture(scope="module")
def studies_run(gear_bearing_fmu, tmp_path_factory):
    """All three studies on a shortened case (2 speeds, 0.5 s per case) on a LocalCluster of 2 workers."""
    out = tmp_path_factory.mktemp("studies")
    cfg = StudyConfig(fmu=gear_bearing_fmu, out=out, **SHORT)
    store = Store(out / "store")
    sweep = run_sweep(cases_for(cfg), store, workers=2, progress=False)
    results = make_studies(cfg, store)
    report = write_report(
        cfg,
        results,
        {
            "cases": len(sweep.ran),
            "ran": len(sweep.ran),
            "skipped": 0,
            "failed": 0,
            "wall_s": sweep.wall_s,
            "workers": 2,
        },
        out / "report" / "index.html",
    )
    return cfg, store, sweep, results, report


def read_csv(path: pathlib.Path) -> list[dict]:
    with open(path) as f:
        return list(csv.DictReader(f))


def test_studies_write_their_files(studies_run):
    """Every study writes its CSV and PNG files and the report shows every figure."""
    cfg, _, sweep, results, report = studies_run
    assert not sweep.failed and sweep.workers == 2
    expected = {
        "speed_sweep": [
            "speed_sweep.csv",
            "fig07_peak_acceleration_vs_speed.png",
            "fig08_rms_vs_speed.png",
            "fig15_peak_dmf_vs_speed.png",
            "fig16_peak_element_force_vs_speed.png",
        ],
        "time_histories": [
            "orbits_vs_speed.csv",
            "dte_vs_speed.csv",
            "spectra_300kmh.csv",
            "marked_frequencies_300kmh.csv",
            "fig09_orbits_vs_speed.png",
            "fig10_dte_vs_speed.png",
            "fig11_bearing_forces_300kmh.png",
            "fig12_spectra_300kmh.png",
        ],
        "smooth_vs_irregular": [
            "smooth_vs_irregular_300kmh.csv",
            "fig13_forces_smooth_vs_irregular.png",
            "fig14_orbits_smooth_vs_irregular.png",
        ],
    }
    html = report.read_text()
    for study, files in expected.items():
        for name in files:
            path = cfg.out / study / name
            assert path.is_file() and path.stat().st_size > 0, path
            if name.endswith(".png"):
                assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
                assert f"{study}/{name}" in html


def test_speed_sweep_curves_and_findings(studies_run):
    """The data behind Figs 8, 15, 16: one row per speed and track, finite values; the seed's findings a
    0.5 s case can show (MODEL.md §8): RMS vertical DMF falls with speed (torque 1847 → 675 N·m),
    bearing 1 above bearing 2, irregular peak DMF and element forces above smooth at 300 km/h."""
    cfg, _, _, _, _ = studies_run
    rows = read_csv(cfg.out / "speed_sweep" / "speed_sweep.csv")
    tracks = {r["track"] for r in rows}
    assert tracks == {"smooth", "smooth:torsional", "german_low:all", "german_low:no_cross_level"}
    assert len(rows) == 4 * len(cfg.speeds_kmh)
    for r in rows:
        assert all(math.isfinite(float(v)) for k, v in r.items() if k != "track")
    smooth = {float(r["speed_kmh"]): r for r in rows if r["track"] == "smooth"}
    assert float(smooth[300]["mesh.force_z.rms"]) < float(smooth[100]["mesh.force_z.rms"])
    for v in cfg.speeds_kmh:
        assert float(smooth[v]["bearing1.force_radial.rms"]) > float(smooth[v]["bearing2.force_radial.rms"])
    for track in ("german_low:all", "german_low:no_cross_level"):
        irregular = next(r for r in rows if r["track"] == track and float(r["speed_kmh"]) == 300)
        assert float(irregular["mesh.force_z.peak"]) > float(smooth[300]["mesh.force_z.peak"])
        for k in range(1, 6):
            assert float(irregular[f"bearing{k}.element_force_max.peak"]) > float(
                smooth[300][f"bearing{k}.element_force_max.peak"]
            )


def test_fig7_full_and_torsional_models_side_by_side(studies_run):
    """Fig. 7 (seed §3.1): peak housing and wheelset accelerations of the full model and of the classical purely
    torsional gear pair (gear.model = torsional), side by side. What a 0.5 s smooth-track case can show, from the
    models' physics: in the torsional model no mesh force acts along X, Y or Z, so bearing 5 (the pinion's thrust
    bearing) carries no helical thrust — its axial RMS falls below 1 % of the full model's (the peak accelerations
    themselves include the torque step's transient and are not ordered at every speed: not asserted); the same
    traction torque gives the same mean DTE (T over the mean mesh stiffness in both models, 1 %). The headline table
    carries one Fig. 7 verdict per panel, consistent with its numbers."""
    cfg, _, _, results, report = studies_run
    rows = read_csv(cfg.out / "speed_sweep" / "speed_sweep.csv")
    full = {float(r["speed_kmh"]): r for r in rows if r["track"] == "smooth"}
    tors = {float(r["speed_kmh"]): r for r in rows if r["track"] == "smooth:torsional"}
    assert set(full) == set(tors) == set(cfg.speeds_kmh)
    for v in cfg.speeds_kmh:
        for name in ("housing.acc_y", "housing.acc_z", "wheelset.acc_y", "wheelset.acc_z"):
            assert math.isfinite(float(tors[v][f"{name}.peak"])) and float(tors[v][f"{name}.peak"]) >= 0
        assert float(tors[v]["bearing5.force_axial.rms"]) < 1e-2 * float(full[v]["bearing5.force_axial.rms"])
        # Same traction torque in both: the mean DTE is T over the mean mesh stiffness in both models (1 %).
        assert float(tors[v]["mesh.dte.mean"]) == pytest.approx(float(full[v]["mesh.dte.mean"]), rel=1e-2)
    numbers = results["speed_sweep"]["numbers"]
    fig7 = [n for n in numbers if n["claim"].startswith("Fig. 7:")]
    assert len(fig7) == 4
    data = results["speed_sweep"]["data"]
    from vtcd_studies.studies import fig7_agreement

    for n, name in zip(fig7, ("housing.acc_y", "housing.acc_z", "wheelset.acc_y", "wheelset.acc_z")):
        agrees, _ = fig7_agreement(data["speeds"], data["smooth"][(name, "peak")], data["torsional"][(name, "peak")])
        assert n["agrees"] == agrees
    html = report.read_text()
    assert "Fig. 7: peak housing lateral acceleration" in html


def test_time_history_data(studies_run):
    """Figs 10 and 12: the DTE at 100 km/h (more torque) lies above the DTE at 300 km/h after settling;
    the DMF spectrum's largest peak between 1.5 and 4 kHz is the GMF, and the marked GMF
    z_g·v/(2π·r0) = 81·83.33/(2π·0.43) = 2498.4 Hz (an oracle independent of the FMU) matches the FMU's
    own mesh.frequency output to 0.1 % (the pinion speed's small oscillation about its mean)."""
    cfg, store, _, _, _ = studies_run
    dte = read_csv(cfg.out / "time_histories" / "dte_vs_speed.csv")
    late = [r for r in dte if float(r["time_s"]) >= cfg.settle]
    assert np.mean([float(r["dte_100kmh_m"]) for r in late]) > np.mean([float(r["dte_300kmh_m"]) for r in late])
    marks = {
        r["name"]: float(r["frequency_Hz"])
        for r in read_csv(cfg.out / "time_histories" / "marked_frequencies_300kmh.csv")
    }
    c = fmu_constants(cfg.fmu)
    gmf = c["gear_teeth"] * 300 / 3.6 / (2 * math.pi * c["rolling_radius"])
    assert marks["GMF"] == pytest.approx(gmf, rel=1e-12)
    assert gmf == pytest.approx(2498.4, abs=0.1)
    smooth_300 = [
        r
        for r in (store.get(k) for k in store_keys(store))
        if r["case"]["speed_kmh"] == 300 and r["case"]["spectrum"] == "smooth"
    ]
    assert smooth_300
    for r in smooth_300:
        assert r["summary"]["mesh.frequency"]["mean"] == pytest.approx(gmf, rel=1e-3)
    spectra = read_csv(cfg.out / "time_histories" / "spectra_300kmh.csv")
    f = np.array([float(r["frequency_Hz"]) for r in spectra])
    p = np.array([float(r["psd_mesh.force_N2_per_Hz"]) for r in spectra])
    band = (f > 1500) & (f < 4000)
    f_peak = f[band][np.argmax(p[band])]
    assert abs(f_peak - gmf) <= (f[1] - f[0]), (f_peak, gmf)


def store_keys(store: Store) -> list[str]:
    return [p.stem for p in store.cases.glob("*.json")]


def test_smooth_vs_irregular_headline(studies_run):
    """Fig. 13's data: irregular peaks above smooth for every bearing and the DMF at 300 km/h, in both
    variants (MODEL.md §8: irregularity raises every peak)."""
    cfg, _, _, _, _ = studies_run
    rows = read_csv(cfg.out / "smooth_vs_irregular" / "smooth_vs_irregular_300kmh.csv")
    assert len(rows) == 6 * len(cfg.components)
    for r in rows:
        assert float(r["peak_irregular_N"]) > float(r["peak_smooth_N"]), r


def test_sweep_reports_failures_and_skips_done_cases(gear_bearing_fmu, tmp_path):
    """The Dask path on a LocalCluster of 1 worker: a case with an out-of-range parameter
    (integrator.dt = 1 s, XML max 1e-4 s) comes back failed with its error, the others succeed; a rerun
    skips the done cases and retries only the failed one."""
    store = Store(tmp_path / "store")
    good = [Case(fmu=gear_bearing_fmu, speed_kmh=v, torque=500.0, stop=0.05, settle=0.01) for v in (200.0, 300.0)]
    bad = Case(
        fmu=gear_bearing_fmu,
        speed_kmh=300.0,
        torque=500.0,
        stop=0.05,
        settle=0.01,
        parameters=(("integrator.dt", 1.0),),
    )
    first = run_sweep(good + [bad], store, workers=1, progress=False)
    assert len(first.ran) == 3 and len(first.failed) == 1
    failed = first.records[first.failed[0]]
    assert failed["status"] == "failed" and "integrator.dt" in failed["error"] and "out of range" in failed["error"]
    assert [list(p) for p in failed["case"]["parameters"]] == [["integrator.dt", 1.0]]
    assert store.get(first.failed[0])["status"] == "failed"  # stored, not lost
    assert all(first.records[k]["status"] == "ok" for k in first.ran if k != first.failed[0])
    second = run_sweep(good + [bad], store, workers=1, progress=False)
    assert sorted(second.skipped) == sorted(k for k in first.ran if k != first.failed[0])
    assert second.ran == first.failed


def test_sweep_on_an_existing_scheduler(gear_bearing_fmu, tmp_path):
    """--scheduler: a LocalCluster on loopback started here, used by address (tcp://127.0.0.1:port);
    a smooth and an irregular case at 300 km/h both run and the irregular one's peak DMF is higher."""
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, host="127.0.0.1", dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        cases = [
            Case(fmu=gear_bearing_fmu, speed_kmh=300.0, torque=675.0, stop=0.3, settle=0.1),
            Case(
                fmu=gear_bearing_fmu,
                speed_kmh=300.0,
                torque=675.0,
                stop=0.3,
                settle=0.1,
                spectrum="german_low",
                seed=2,
                components="no_cross_level",
            ),
        ]
        r = run_sweep(cases, Store(tmp_path / "store"), scheduler=cluster.scheduler_address, progress=False)
    assert not r.failed and len(r.ran) == 2
    smooth, irregular = (r.records[k] for k in r.ran)
    if smooth["case"]["spectrum"] != "smooth":
        smooth, irregular = irregular, smooth
    assert irregular["summary"]["mesh.force"]["peak"] > smooth["summary"]["mesh.force"]["peak"]
