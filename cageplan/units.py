"""Lengths as people read them: separations in the display unit, with sensible precision.

CSV and JSON keep full precision in the config's units; everything a person
reads (progress, the closing table, ``summary.md``) shows lengths in the
display unit, to 0.01 mm.
"""

from __future__ import annotations

from dataclasses import dataclass

#: Metres per unit.
UNIT_METRES = {"m": 1.0, "mm": 1e-3}
#: Decimals shown per display unit: 0.01 mm either way.
UNIT_DECIMALS = {"m": 5, "mm": 2}


@dataclass(frozen=True)
class LengthDisplay:
    """How lengths of a config are shown.

    Attributes
    ----------
    units : str
        The config's units (``m`` or ``mm``).
    display : str
        The unit shown (``m`` or ``mm``).
    """

    units: str = "m"
    display: str = "mm"

    @classmethod
    def for_config(cls, units: str, display: str | None = None) -> "LengthDisplay":
        """The default display: millimetres, the unit people read cages in."""
        return cls(units=units, display=display or "mm")

    @property
    def scale(self) -> float:
        return UNIT_METRES[self.units] / UNIT_METRES[self.display]

    def number(self, value) -> str:
        """``value`` (config units) as a number in the display unit, or ``—`` where it does not exist."""
        if value is None or value != value:
            return "—"
        return f"{float(value) * self.scale:.{UNIT_DECIMALS[self.display]}f}"

    def __call__(self, value) -> str:
        """``value`` with its unit, e.g. ``58.44 mm``."""
        text = self.number(value)
        return text if text == "—" else f"{text} {self.display}"
