"""Colour words: the name of the table colour nearest to an entity's rgb."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

# A small nearest-colour table (sRGB in [0, 1]); matched in CIE Lab so that "nearest" is
# roughly perceptual.
COLOURS: Mapping[str, tuple[float, float, float]] = {
    "red": (0.8, 0.1, 0.1),
    "orange": (0.95, 0.5, 0.1),
    "yellow": (0.95, 0.85, 0.15),
    "green": (0.2, 0.6, 0.25),
    "blue": (0.15, 0.35, 0.85),
    "light blue": (0.6, 0.8, 0.95),
    "purple": (0.5, 0.25, 0.6),
    "pink": (0.95, 0.6, 0.75),
    "brown": (0.5, 0.32, 0.18),
    "tan": (0.8, 0.68, 0.5),
    "white": (0.96, 0.96, 0.96),
    "light grey": (0.75, 0.75, 0.75),
    "grey": (0.5, 0.5, 0.5),
    "black": (0.08, 0.08, 0.08),
}


def _lab(rgb: Sequence[float]) -> tuple[float, float, float]:
    def lin(c):
        c = min(max(float(c), 0.0), 1.0)
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4

    r, g, b = (lin(c) for c in rgb)
    x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047
    y = 0.2126 * r + 0.7152 * g + 0.0722 * b
    z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883

    def f(t):
        return t ** (1 / 3) if t > 216 / 24389 else (24389 / 27 * t + 16) / 116

    fx, fy, fz = f(x), f(y), f(z)
    return 116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)


_COLOUR_LAB = {name: _lab(rgb) for name, rgb in COLOURS.items()}


def colour_name(rgb: Sequence[float]) -> str:
    """Name of the table colour nearest to ``rgb`` (sRGB in [0, 1])."""
    lab = _lab(rgb)
    return min(_COLOUR_LAB, key=lambda n: math.dist(lab, _COLOUR_LAB[n]))
