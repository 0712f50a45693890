"""The bearing catalogue: ``rotorlab/data/bearings.csv``, one row per bearing, each with its
source. Lengths are stored in mm there (as catalogues print them) and converted to SI here."""

from __future__ import annotations

import csv
import difflib
from functools import lru_cache
from importlib import resources

from ..materials import STEEL, Material
from .geometry import BallBearing

_LENGTHS_MM = {
    "ball_diameter_mm": "ball_diameter",
    "pitch_diameter_mm": "pitch_diameter",
    "inner_groove_radius_mm": "inner_groove_radius",
    "outer_groove_radius_mm": "outer_groove_radius",
    "clearance_mm": "clearance",
    "bore_mm": "bore",
    "outside_diameter_mm": "outside_diameter",
    "width_mm": "width",
}


@lru_cache(maxsize=1)
def _rows() -> dict[str, dict[str, str]]:
    text = resources.files("rotorlab").joinpath("data/bearings.csv").read_text(encoding="utf-8")
    return {row["name"]: row for row in csv.DictReader(text.splitlines())}


def catalogue() -> list[str]:
    """Names of the catalogue bearings.

    Returns
    -------
    list of str
        The designations in ``rotorlab/data/bearings.csv``, in file order.
    """
    return list(_rows())


def bearing_source(name: str) -> str:
    """Where the catalogue row for a bearing comes from.

    Parameters
    ----------
    name : str
        Designation of a catalogue bearing, e.g. "6206" (surrounding blanks ignored).

    Returns
    -------
    str
        The row's ``source`` column (catalogue or publication the dimensions are taken from).

    Raises
    ------
    TypeError
        If ``name`` is not a string.
    ValueError
        If ``name`` is not in the catalogue (the message suggests close matches).
    """
    return _row(name)["source"]


def _row(name: str) -> dict[str, str]:
    if not isinstance(name, str):
        raise TypeError(f"name must be a bearing designation string, got {name!r}")
    rows = _rows()
    key = name.strip()
    if key not in rows:
        close = difflib.get_close_matches(key, list(rows), n=3, cutoff=0.3)
        hint = f"; did you mean {', '.join(map(repr, close))}?" if close else ""
        raise ValueError(
            f"name={name!r} is not in the catalogue (known: {', '.join(rows)}){hint}"
        )
    return rows[key]


def bearing(name: str, *, material: Material = STEEL, **overrides) -> BallBearing:
    """The catalogue bearing ``name`` as a :class:`BallBearing` (SI units).

    The catalogue stores lengths in mm; they are converted to m here. Any field can be
    overridden by keyword, e.g. ``bearing("6206", clearance=0.0)``.

    Parameters
    ----------
    name : str
        Designation of a catalogue bearing, e.g. "6206" (see :func:`catalogue`).
    material : Material, optional
        Material of balls and rings; default :data:`rotorlab.materials.STEEL`.
    **overrides
        Fields of :class:`BallBearing` replacing the catalogue values, in SI units (m, rad).

    Returns
    -------
    BallBearing
        The bearing, validated by :class:`BallBearing` (overrides included).

    Raises
    ------
    TypeError
        If ``name`` is not a string, or an override is not a :class:`BallBearing` field.
    ValueError
        If ``name`` is not in the catalogue, or the overridden geometry is invalid.
    """
    row = _row(name)
    fields = {si: float(row[col]) * 1e-3 for col, si in _LENGTHS_MM.items()}
    fields.update(
        n_balls=int(row["n_balls"]),
        contact_angle=float(row["contact_angle_rad"]),
        material=material,
        name=row["name"],
    )
    fields.update(overrides)
    return BallBearing(**fields)
