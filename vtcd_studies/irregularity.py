"""Track irregularity for the studies, generated in Python from the spectra of MODEL.md §6.

The studies sample it here (so a case's samples are fixed by its seed, independent of the FMU's own
generator) and feed it through the FMU's irregularity inputs at the wheelset's travelled distance s.

Spectra (one-sided, Ω in rad/m, S_Ω in m²/(rad/m); the cross-level spectrum is of the
cross-level *angle* in rad²/(rad/m)):
- German high-speed low/high interference (MODEL.md §6): vertical profile S_v, alignment S_a,
  cross-level S_c and gauge S_g, with Ω_c = 0.8246, Ω_r = 0.0206, Ω_s = 0.438 rad/m, b = 0.75 m.
- Chinese ballastless track TB/T 3352-2014: S(f) = A/fⁿ piecewise, f in 1/m, S in mm²/(1/m)
  (converted to m²/(1/m) once, in `tbt3352_psd`).

Sampling (MODEL.md §6): x(s) = Σ_k √(2·S_f(f_k)·Δf)·cos(2π·f_k·s + φ_k), with f_k = k·Δf on the
stated wavelength band (default 1–120 m), Δf = 1/L and φ_k uniform from a seeded generator. With
f_k on an exact 1/L grid the series is evaluated by one inverse real FFT on a grid of step ds and
is periodic with period L; values between grid points are interpolated linearly.

Rail components (sign conventions of GearBearing's inputs: vertical positive downward Z,
lateral positive to the right Y): vertical profile z_v = (z_L + z_R)/2, cross-level angle
θ_c = (z_L − z_R)/(2b), alignment y_a = (y_L + y_R)/2, gauge g = y_R − y_L (positive widening:
the right rail moves right and the left rail left). Hence z_L = z_v + b·θ_c, z_R = z_v − b·θ_c,
y_L = y_a − g/2, y_R = y_a + g/2.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

# German high-speed spectra constants, MODEL.md §6 (rad/m, m).
OMEGA_C = 0.8246  # rad/m, Ω_c
OMEGA_R = 0.0206  # rad/m, Ω_r
OMEGA_S = 0.438  # rad/m, Ω_s
HALF_CONTACT_DISTANCE = 0.75  # m, b: half the distance between the two rails' contact points
GERMAN_LEVELS = {
    # m·rad: (A_v, A_a, A_g), MODEL.md §6
    "german_low": (4.032e-7, 2.119e-7, 5.32e-8),
    "german_high": (1.080e-6, 6.125e-7, 1.032e-7),
}
# TB/T 3352-2014 (MODEL.md §6): breaks in 1/m, then A [mm²/(1/m)] and n per segment.
TBT3352 = {
    "vertical": (
        (0.0187, 0.0474, 0.1533),
        (1.0544e-5, 3.5588e-3, 1.9784e-2, 3.9488e-4),
        (3.3891, 1.9271, 1.3643, 3.4516),
    ),
    "alignment": ((0.045, 0.1234), (3.9513e-3, 1.1047e-2, 7.5633e-4), (1.8670, 1.5354, 2.8171)),
    "cross_level": ((0.0258, 0.1163), (3.6148e-3, 4.3685e-2, 4.5867e-3), (1.7278, 1.0461, 2.0939)),
    "gauge": ((0.1090, 0.2938), (5.4978e-2, 5.0701e-3, 1.8778e-4), (0.8282, 1.9037, 4.5948)),
}
SPECTRA = ("german_low", "german_high", "tbt3352")
COMPONENTS = ("vertical", "alignment", "cross_level", "gauge")
MM2_TO_M2 = 1e-6  # mm² → m²


class IrregularityError(ValueError):
    """A bad argument to the irregularity generator; the message names it, its value and what was expected."""


def german_psd_omega(spectrum: str, component: str, omega: np.ndarray) -> np.ndarray:
    """German high-speed spectrum S_Ω(Ω) [m²/(rad/m); rad²/(rad/m) for cross-level] at Ω [rad/m]."""
    if spectrum not in GERMAN_LEVELS:
        raise IrregularityError(f"spectrum = {spectrum!r}: expected one of {sorted(GERMAN_LEVELS)}")
    a_v, a_a, a_g = GERMAN_LEVELS[spectrum]
    w2 = np.asarray(omega, dtype=float) ** 2
    base = OMEGA_C**2 / ((w2 + OMEGA_R**2) * (w2 + OMEGA_C**2))
    if component == "vertical":
        return a_v * base
    if component == "alignment":
        return a_a * base
    if component == "cross_level":
        return (a_v / HALF_CONTACT_DISTANCE**2) * base * w2 / (w2 + OMEGA_S**2)
    if component == "gauge":
        return a_g * base * w2 / (w2 + OMEGA_S**2)
    raise IrregularityError(f"component = {component!r}: expected one of {COMPONENTS}")


def tbt3352_psd(component: str, f: np.ndarray) -> np.ndarray:
    """TB/T 3352-2014 spectrum S_f(f) [m²/(1/m)] at spatial frequency f [1/m] (cross-level in m²: height difference)."""
    if component not in TBT3352:
        raise IrregularityError(f"component = {component!r}: expected one of {COMPONENTS}")
    breaks, a, n = TBT3352[component]
    f = np.asarray(f, dtype=float)
    segment = np.searchsorted(np.asarray(breaks), f, side="right")
    return np.asarray(a)[segment] / f ** np.asarray(n)[segment] * MM2_TO_M2


def psd_f(spectrum: str, component: str, f: np.ndarray) -> np.ndarray:
    """One-sided PSD S_f(f) per unit spatial frequency f [1/m]: S_f(f) = 2π·S_Ω(2πf) for the German spectra."""
    if spectrum == "tbt3352":
        return tbt3352_psd(component, f)
    return 2.0 * math.pi * german_psd_omega(spectrum, component, 2.0 * math.pi * np.asarray(f, dtype=float))


@dataclasses.dataclass(frozen=True)
class IrregularitySpec:
    """What to generate: spectrum name, seed, wavelength band [m], period L [m] and grid step ds [m]."""

    spectrum: str = "german_low"
    seed: int = 0
    wavelength_min: float = 1.0  # m, shortest wavelength in the series (MODEL.md §6: band 1–120 m)
    wavelength_max: float = 120.0  # m, longest wavelength
    # m: period of the series; 2^16 grid points at ds = 0.05 m, longer than any study's run (350 km/h for
    # 3 s is 292 m), and Δf = 1/L = 3.05e-4 1/m gives about 3250 components in the 1–120 m band.
    length: float = 3276.8
    ds: float = 0.05  # m: 20 grid points per shortest (1 m) wavelength; the linear interpolation between them
    # loses at most 1 − sinc²(ds/λ) ≈ 0.8 % of the 1 m component's power

    def validate(self) -> None:
        """Checks every field; raises IrregularityError naming the first bad one."""
        if self.spectrum not in SPECTRA:
            raise IrregularityError(f"spectrum = {self.spectrum!r}: expected one of {SPECTRA}")
        if not (0 < self.wavelength_min < self.wavelength_max):
            raise IrregularityError(
                f"wavelength band = ({self.wavelength_min}, {self.wavelength_max}) m: expected 0 < min < max"
            )
        if not (self.length >= self.wavelength_max):
            raise IrregularityError(
                f"length = {self.length} m: expected at least wavelength_max = {self.wavelength_max} m"
            )
        if not (0 < self.ds <= self.wavelength_min / 4):
            raise IrregularityError(
                f"ds = {self.ds} m: expected 0 < ds <= wavelength_min/4 = {self.wavelength_min / 4} m"
            )


class TrackIrregularity:
    """Four rail irregularities [m] on a grid s_j = j·ds over one period L, evaluated at any s [m]."""

    def __init__(self, spec: IrregularitySpec):
        spec.validate()
        self.spec = spec
        n = int(round(spec.length / spec.ds))
        self.n = n
        self.length = n * spec.ds  # m, the exact period
        df = 1.0 / self.length  # 1/m
        k = np.arange(n // 2 + 1)
        f = k * df
        band = (f >= 1.0 / spec.wavelength_max) & (f <= 1.0 / spec.wavelength_min)
        rng = np.random.default_rng(spec.seed)
        self.components: dict[str, np.ndarray] = {}
        for name in COMPONENTS:
            phases = rng.uniform(0.0, 2.0 * math.pi, size=f.size)
            amplitude = np.zeros_like(f)
            amplitude[band] = np.sqrt(2.0 * psd_f(spec.spectrum, name, f[band]) * df)
            # irfft of X_k gives (1/n)·Σ X_k e^{2πikj/n} with the k>0 terms doubled by Hermitian symmetry:
            # X_k = n·a_k/2·e^{iφ_k} yields Σ a_k cos(2π f_k s_j + φ_k).
            spectrum = n * amplitude / 2.0 * np.exp(1j * phases)
            self.components[name] = np.fft.irfft(spectrum, n=n)
        self.s = np.arange(n) * spec.ds  # m

    def component(self, name: str, s: np.ndarray) -> np.ndarray:
        """One component (vertical, alignment [m], cross_level [rad for German, m for TB/T], gauge [m]) at s [m]."""
        if name not in self.components:
            raise IrregularityError(f"component = {name!r}: expected one of {COMPONENTS}")
        grid = self.components[name]
        x = np.mod(np.asarray(s, dtype=float), self.length) / self.spec.ds
        j = np.floor(x).astype(np.int64) % self.n
        frac = x - np.floor(x)
        return grid[j] * (1.0 - frac) + grid[(j + 1) % self.n] * frac

    def rails(self, s: np.ndarray, cross_level: bool = True) -> dict[str, np.ndarray]:
        """Left/right vertical [m, +down] and lateral [m, +right] at distance s [m], keyed like GearBearing's inputs.

        cross_level = False leaves the cross-level component out (both rails share the vertical profile).
        """
        z_v = self.component("vertical", s)
        y_a = self.component("alignment", s)
        c = self.component("cross_level", s) if cross_level else np.zeros_like(z_v)
        g = self.component("gauge", s)
        # German cross-level is an angle θ_c (rad): z_L − z_R = 2b·θ_c; TB/T's is the height difference (m).
        half_difference = HALF_CONTACT_DISTANCE * c if self.spec.spectrum != "tbt3352" else c / 2.0
        return {
            "left.vertical": z_v + half_difference,
            "right.vertical": z_v - half_difference,
            "left.lateral": y_a - g / 2.0,
            "right.lateral": y_a + g / 2.0,
        }
