"""The one-page HTML report: figures of every study and a table of headline numbers beside the seed's."""

from __future__ import annotations

import datetime
import html
import pathlib

from .studies import StudyConfig

CAVEATS = [
    "Cross-level irregularity: until commit 3c4ea21 the gearbox housing could not roll with the axle, so a 1 mm "
    "cross-level step loaded bearings 1 and 2 by about 220 kN each. The housing's roll and yaw now follow the axle "
    "(src/drive_unit/mod.rs); the 'no_cross_level' variant (both rails share the vertical profile) is kept for "
    "comparison with older results.",
    "Fig. 7's 'model 2' is GearBearing with gear.model = torsional: the same mesh stiffness, backlash and damping act "
    "only between the pinion and gear rotations relative to the housing, and the housing takes the reaction couple "
    "(carried to the frame by the C-bracket). The seed gives no equations for its model 2 (it cites a previous "
    "model); this reaction path is vtcd's choice (src/drive_unit/mod.rs). With no translational or axial mesh force, "
    "the housing's lateral acceleration loses the helical thrust at the gear-mesh frequency.",
    "All runs use GearBearing (one drive unit on a rigid track). The VehicleTrack FMU (whole car, flexible track) "
    "can be selected with --fmu once its adapter is written (wheelset positions for the irregularity inputs).",
    "Bearings 3 and 5 (and 4) have identical x-z orbits: the pinion (X, Y, Z, θ_p) and the housing (X, Y, Z, β_h) "
    "have no roll or yaw relative to each other, so the inner-ring offset is the same at every bearing on the pinion.",
    "Irregularity is generated in Python (vtcd_studies.irregularity) and fed through the FMU's irregularity inputs, so "
    "every case of a sweep sees exactly the samples its seed names; the FMU's own irregularity.source = spectrum "
    "generator (issue 6) is not used by the studies.",
    "Each speed is a separate constant-speed run (prescribed speed) with the traction characteristic's torque "
    "applied as a step at t = 0; the seed's acceleration process is a single run through the speeds.",
]


def _table(numbers: list[dict]) -> str:
    rows = []
    for n in numbers:
        if n["agrees"] is None:
            verdict, colour = "observation", "#eeeeee"
        else:
            verdict = "agrees" if n["agrees"] else "disagrees"
            colour = "#e6f4e6" if n["agrees"] else "#fbe9e7"
        rows.append(
            f"<tr style='background:{colour}'><td>{html.escape(n['claim'])}</td><td>{html.escape(n['vtcd'])}</td><td>{verdict}</td></tr>"
        )
    return (
        "<table><tr><th>seed's finding (MODEL.md §8)</th><th>vtcd (measured)</th><th>verdict</th></tr>"
        + "".join(rows)
        + "</table>"
    )


def write_report(cfg: StudyConfig, results: dict, sweep_info: dict, path: pathlib.Path) -> pathlib.Path:
    """Writes results/report/index.html (figures referenced relative to it); returns its path."""
    path.parent.mkdir(parents=True, exist_ok=True)
    checked = [n for r in results.values() for n in r["numbers"] if n["agrees"] is not None]
    total = len(checked)
    agree = sum(n["agrees"] for n in checked)
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'><title>vtcd studies</title>",
        "<style>body{font-family:sans-serif;max-width:1400px;margin:auto}table{border-collapse:collapse}"
        "td,th{border:1px solid #999;padding:3px 6px;font-size:13px}img{max-width:100%}</style></head><body>",
        "<h1>vtcd: the seed's studies on GearBearing</h1>",
        f"<p>Generated {datetime.datetime.now().isoformat(timespec='seconds')} from <code>{html.escape(cfg.fmu)}</code>. "
        f"{agree} of {total} checked findings agree with the seed.</p>",
        "<h2>Setup</h2><ul>",
        f"<li>Traction characteristic: constant rotor torque up to {cfg.traction.corner_speed_kmh:g} km/h, then constant "
        f"power {cfg.traction.power_w / 1e3:g} kW per motor (CRH380A: 9.6 MW over 24 motors; corner speed assumed); "
        f"torque {cfg.torque(cfg.speeds_kmh[0]):.0f} N·m at {cfg.speeds_kmh[0]:g} km/h, "
        f"{cfg.torque(cfg.speeds_kmh[-1]):.0f} N·m at {cfg.speeds_kmh[-1]:g} km/h.</li>",
        f"<li>Speeds {list(cfg.speeds_kmh)} km/h; {cfg.stop:g} s per case, statistics over t ≥ {cfg.settle:g} s; "
        "communication step 5e-5 s (20 kHz outputs; irregularity fed every step at s = v·t), integrator Δt = 1e-5 s.</li>",
        f"<li>Irregular track: {cfg.spectrum}, seeds {list(cfg.seeds)}, wavelengths 1-120 m, trigonometric series; "
        f"variants {list(cfg.components)}.</li>",
        f"<li>Sweep: {sweep_info.get('cases', '?')} cases, {sweep_info.get('ran', '?')} run now and "
        f"{sweep_info.get('skipped', '?')} taken from the store, {sweep_info.get('failed', 0)} failed, "
        f"{sweep_info.get('wall_s', 0):.1f} s on {sweep_info.get('workers', '?')} Dask workers.</li></ul>",
        "<p>Percentages agree when within a factor of 1.5 of the seed's; a spectral line is 'shown' when the "
        "PSD within ±2 % of its frequency stands 6 dB or more above the median from 0.7 to 1.3 times it.</p>",
        "<h2>Caveats: where vtcd cannot or does not yet reproduce the seed</h2><ul>",
        "".join(f"<li>{html.escape(c)}</li>" for c in CAVEATS),
        "</ul>",
    ]
    for name, r in results.items():
        parts.append(f"<h2>{html.escape(name.replace('_', ' '))}</h2>")
        if r["numbers"]:
            parts.append(_table(r["numbers"]))
        for fig in r["figures"]:
            parts.append(f"<p><img src='../{html.escape(name)}/{html.escape(fig)}' alt='{html.escape(fig)}'></p>")
        parts.append(f"<p>CSV files: <code>{html.escape(name)}/*.csv</code></p>")
    parts.append("</body></html>")
    path.write_text("\n".join(parts))
    return path
