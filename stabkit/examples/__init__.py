"""Bundled designs (``*.toml``) and literature cases (:mod:`stabkit.examples.viana2022`)."""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from ..errors import InputError

__all__ = ["bundled_example"]


def bundled_example(name: str = "spindle") -> Path:
    """Path of a design bundled in ``stabkit/examples`` (``spindle``, ``spindle_film_given``,
    ``rule_violation``, ``invalid``, ``oil_two_axial_groove``, ``lobed_elliptical``,
    ``viana2022``, ``spindle_tolerance``).

    Raises
    ------
    InputError
        When there is no bundled design of that name.
    """
    path = resources.files("stabkit.examples") / f"{name}.toml"
    if not path.is_file():
        raise InputError(f"no bundled example \"{name}\".")
    return Path(str(path))
