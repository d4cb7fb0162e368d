"""Data written out: strict JSON, and user text made safe for a terminal, XML or a figure.

Every JSON file or text the package writes goes through :func:`strict_json` (the command
line's ``--json`` outputs, ``report.json``) or :func:`strict_data` (the dict forms of the
results): numpy values become plain Python, and a number that is not finite becomes
``null``, as strict parsers require (no ``NaN`` or ``Infinity``). Where a result knows what
such a value means, its ``to_dict`` states it in a field beside it (a mode's
``"log_decrement": null`` has ``"overdamped": true``; a support design's
``"certified": [null]`` has the ``status`` and ``message`` saying why no certificate was
verified); every value replaced is also listed, with its path, under ``"unknown"``.

Text a user wrote (a design's name) can hold control characters and terminal escape
sequences: :func:`clean_text` renders them harmless for a terminal and for XML 1.0.

Examples
--------
>>> print(strict_json({"zeta": 0.5, "log_decrement": float("inf"), "overdamped": True}))
{
  "zeta": 0.5,
  "log_decrement": null,
  "overdamped": true,
  "unknown": [
    {
      "path": "/log_decrement",
      "reason": "not a finite number (inf)"
    }
  ]
}
>>> clean_text("spindle\\x1b[31m red\\x07")
'spindle red\\\\x07'
"""

from __future__ import annotations

import json
import re
from typing import Any

import numpy as np

__all__ = ["jsonable", "strict_data", "strict_json", "clean_text"]

#: Terminal escape sequences: CSI (``ESC [ ... final``), OSC (``ESC ] ... BEL or ESC \\``)
#: and the two-character ones (``ESC x``).
_ESCAPE = re.compile(r"\x1b\[[0-?]*[ -/]*[@-~]|\x1b\][^\x07\x1b]*(?:\x07|\x1b\\)?"
                     r"|\x1b[@-_]?|\x9b[0-?]*[ -/]*[@-~]")
#: Characters that are neither printable on a terminal nor allowed in XML 1.0: C0 and C1
#: controls, DEL, surrogates and the non-characters U+FFFE, U+FFFF.
_CONTROL = re.compile("[\x00-\x1f\x7f-\x9f\ud800-\udfff\ufffe\uffff]")


def jsonable(value: Any, unknown: list[dict] | None = None, path: str = "") -> Any:
    """Plain JSON values: numpy scalars and arrays to Python, a non-finite float to None.

    Parameters
    ----------
    value : Any
        Dicts, lists, tuples, numpy arrays and scalars, and JSON values.
    unknown : list, optional
        Receives ``{"path": ..., "reason": ...}`` for each non-finite float replaced.
    path : str
        Where ``value`` sits, as ``unknown`` names it ("threshold/margin").
    """
    if isinstance(value, dict):
        return {str(k): jsonable(v, unknown, f"{path}/{k}") for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v, unknown, f"{path}[{i}]") for i, v in enumerate(value)]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist(), unknown, path)
    if isinstance(value, (np.floating, float)):
        if np.isfinite(value):
            return float(value)
        if unknown is not None:
            unknown.append({"path": path, "reason": f"not a finite number ({value})"})
        return None
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value


def strict_data(data: dict) -> dict:
    """``data`` as plain JSON values (:func:`jsonable`) with the key ``"unknown"`` added:
    the path and reason of every non-finite value written as None (an empty list when
    there is none).

    Parameters
    ----------
    data : dict
        A result's dict form; it must not have the key ``"unknown"`` itself.
    """
    unknown: list[dict] = []
    out = jsonable(data, unknown)
    out["unknown"] = unknown
    return out


def strict_json(data: dict, indent: int | None = 2) -> str:
    """``data`` as strict JSON text (:func:`strict_data`, no ``NaN`` or ``Infinity``).

    Parameters
    ----------
    data : dict
        A result's dict form.
    indent : int or None
        Indentation of the text (None: one line).
    """
    return json.dumps(strict_data(data), indent=indent, allow_nan=False)


def clean_text(text: str) -> str:
    """``text`` without terminal escape sequences, its other control characters written
    as visible escapes (``\\x07``), so it prints as itself and is valid in XML 1.0.

    Parameters
    ----------
    text : str
        Text from a user, e.g. a design's name.
    """
    text = _ESCAPE.sub("", str(text))
    return _CONTROL.sub(lambda m: m.group().encode("unicode_escape", "backslashreplace")
                        .decode("ascii"), text)
