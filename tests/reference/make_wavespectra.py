"""Reference values of the independent `wavespectra` package for tests/reference/wavespectra_waves.json.

Run in a throwaway virtual environment, not the project's .venv (wavespectra is not a project
dependency)::

    python3 -m venv /tmp/ws && /tmp/ws/bin/pip install wavespectra
    /tmp/ws/bin/python tests/reference/make_wavespectra.py > tests/reference/wavespectra_waves.json

wavespectra (https://github.com/wavespectra/wavespectra) works in Hz with spectra E(f) in m^2 s
(so S(w) = E(f) / (2 pi) at w = 2 pi f), uses scipy's g = 9.80665 m/s^2, parameterises
Pierson-Moskowitz and JONSWAP by the Phillips constant alpha and the peak frequency fp (or
rescales numerically to a given Hs), and has the Cartwright cos-2s spreading normalised by a
discrete sum over the direction grid (degrees, output per degree). It has no Torsethaugen
spectrum. Everything is stored in its own units; the tests convert.
"""

import datetime
import json
import sys
from importlib.metadata import version

import numpy as np
import scipy.constants
from wavespectra.construct.direction import cartwright
from wavespectra.construct.frequency import jonswap, pierson_moskowitz


def floats(a):
    return [float(x) for x in np.asarray(a).ravel()]


def grid(fp):
    """0.02 ... 1.0 Hz in 0.005 Hz steps, plus fp itself (sorted)."""
    f = np.round(np.arange(0.02, 1.0 + 1e-9, 0.005), 10)
    return np.unique(np.append(f, fp))


def wide_grid():
    """0.001 ... 10 Hz in 0.001 Hz steps, for the integrated statistics."""
    return np.round(np.arange(0.001, 10.0 + 1e-9, 0.001), 10)


def stats(spec):
    return {
        "hs": float(spec.spec.hs()),
        "tm01": float(spec.spec.tm01()),
        "tm02": float(spec.spec.tm02()),
        "tp": float(spec.spec.tp()),
    }


out = {
    "source": {
        "package": "wavespectra",
        "version": version("wavespectra"),
        "numpy": version("numpy"),
        "python": sys.version.split()[0],
        "g": scipy.constants.g,
        "generated": datetime.date.today().isoformat(),
        "script": "tests/reference/make_wavespectra.py",
        "number_format": "Python repr (round-trips IEEE-754 doubles)",
    },
    "schema": (
        "cases[name] is a list of {inputs..., 'freq' (Hz) or 'dir' (deg), 'out': values}; "
        "spectra E(f) in m^2 s (per Hz), spreading g(theta) in 1/rad (wavespectra's 1/deg "
        "times 180/pi); 'stats' are wavespectra's hs() (m), tm01(), tm02(), tp() (s) on the "
        "0.001-10 Hz grid."
    ),
    "functions": {
        "pierson_moskowitz": "pierson_moskowitz(freq, fp, alpha): alpha g^2 (2 pi)^-4 f^-5 exp(-1.25 (f/fp)^-4)",
        "jonswap": "jonswap(freq, fp, alpha, gamma, sigma_a=0.07, sigma_b=0.09): PM times gamma^exp(-(f-fp)^2/(2 sigma^2 fp^2))",
        "jonswap_hs": "jonswap(freq, fp, gamma=gamma, hs=hs): rescaled by (hs / hs_numeric)^2 on the wide grid",
        "cartwright": "cartwright(dir, dm, dspr): cos(dtheta/2)^(2s), s = 2/dspr_rad^2 - 1, normalised by the sum over dir",
    },
    "cases": {"pierson_moskowitz": [], "jonswap": [], "jonswap_hs": [], "cartwright": []},
}

for fp in [0.08, 0.125, 0.2]:
    f = grid(fp)
    e = pierson_moskowitz(f, fp, alpha=0.0081)
    out["cases"]["pierson_moskowitz"].append(
        {"fp": fp, "alpha": 0.0081, "freq": floats(f), "out": floats(e),
         "stats": stats(pierson_moskowitz(wide_grid(), fp, alpha=0.0081))}
    )

for fp, alpha, gamma in [(0.1, 0.0081, 1.0), (0.1, 0.01, 2.0), (0.125, 0.0081, 3.3), (0.18, 0.006, 5.0)]:
    f = grid(fp)
    e = jonswap(f, fp, alpha=alpha, gamma=gamma)
    out["cases"]["jonswap"].append(
        {"fp": fp, "alpha": alpha, "gamma": gamma, "freq": floats(f), "out": floats(e),
         "stats": stats(jonswap(wide_grid(), fp, alpha=alpha, gamma=gamma))}
    )

for hs, fp, gamma in [(2.0, 0.1, 1.0), (3.0, 0.1, 3.3), (6.0, 0.08, 5.0), (1.5, 0.2, 7.0)]:
    wide = wide_grid()
    e_wide = jonswap(wide, fp, gamma=gamma, hs=hs)
    # The factor wavespectra applied, so that the test can rescale on the short grid.
    factor = float((hs / jonswap(wide, fp, gamma=gamma).spec.hs()) ** 2)
    f = grid(fp)
    out["cases"]["jonswap_hs"].append(
        {"hs": hs, "fp": fp, "gamma": gamma, "freq": floats(f),
         "out": floats(factor * jonswap(f, fp, gamma=gamma)), "scale": factor, "stats": stats(e_wide)}
    )

for dspr in [20.0, 30.0, 45.0]:
    d = np.arange(0.0, 360.0, 5.0)
    gth = cartwright(d, 0.0, dspr) * (180.0 / np.pi)
    s = 2.0 / np.deg2rad(dspr) ** 2 - 1.0
    out["cases"]["cartwright"].append({"dspr": dspr, "s": float(s), "dir": floats(d), "out": floats(gth)})

json.dump(out, sys.stdout, indent=1)
sys.stdout.write("\n")
