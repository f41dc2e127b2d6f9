"""The ``mss`` package: every public name lives in one submodule (one MSS folder) and
``marine_dynamics.mss`` re-exports that same object."""

from __future__ import annotations

import importlib
import pkgutil

import pytest

from marine_dynamics import mss

SUBMODULES = sorted(
    m.name for m in pkgutil.iter_modules(mss.__path__) if not m.name.startswith("_")
)


def _owners() -> dict[str, list[str]]:
    owners: dict[str, list[str]] = {}
    for sub in SUBMODULES:
        module = importlib.import_module(f"marine_dynamics.mss.{sub}")
        for name in module.__all__:
            owners.setdefault(name, []).append(sub)
    return owners


def test_the_submodules_are_msss_folders() -> None:
    assert SUBMODULES == [
        "auv",
        "environment",
        "gnc",
        "hydro",
        "hydrodynamics",
        "kinematics",
        "maneuvering",
        "modeling",
        "numerical_methods",
        "ships",
        "usv",
    ]


def test_the_submodules_together_export_exactly_mss_all_once_each() -> None:
    owners = _owners()
    assert sorted(owners) == sorted(mss.__all__)
    assert {name: subs for name, subs in owners.items() if len(subs) > 1} == {}
    assert len(set(mss.__all__)) == len(mss.__all__)


@pytest.mark.parametrize("name", mss.__all__)
def test_every_name_is_importable_from_its_submodule_and_is_the_same_object(name: str) -> None:
    (sub,) = _owners()[name]
    module = importlib.import_module(f"marine_dynamics.mss.{sub}")
    obj = getattr(module, name)
    assert obj is getattr(mss, name)
    # The submodule holds the MSS call-form wrapper too (a missing argument is a MarineError).
    assert getattr(obj, "__wrapped__", None) is not None


def test_names_sit_in_msss_folders() -> None:
    from marine_dynamics.mss import auv, gnc, hydro, kinematics, maneuvering, ships, usv

    assert kinematics.Rzyx is mss.Rzyx
    assert auv.remus100 is mss.remus100
    assert usv.otter is mss.otter
    assert ships.osv is mss.osv  # MSS keeps osv.m in CRAFT/SHIP/models
    assert hydro.Hoerner is mss.Hoerner  # HYDRO/Hoerner.m
    assert gnc.sat is mss.sat
    assert maneuvering.turncircle is mss.turncircle
