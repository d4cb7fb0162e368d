"""TOML text of a table as :mod:`tomllib` reads it: the inverse of ``tomllib.loads``.

Enough of TOML for a design file: tables of strings, integers, floats, booleans, arrays and
inline tables; a table of tables below a section is written with dotted keys, an array of
tables as ``[[name]]`` entries. Floats are written with :func:`repr`, so that
``tomllib.loads(dumps(table)) == table`` holds exactly.
"""

from __future__ import annotations

import json
import re
from typing import Any

__all__ = ["dumps"]

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(key: str) -> str:
    return key if _BARE_KEY.match(key) else json.dumps(key, ensure_ascii=False)


def _value(value: Any) -> str:
    """One TOML value, inline."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):       # JSON's escapes are all TOML escapes
        return json.dumps(value, ensure_ascii=False)
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):     # repr reads back exactly; inf and nan are TOML's too
        return repr(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(v)}" for k, v in value.items()) + " }"
    raise TypeError(f"{type(value).__name__} has no TOML form.")


def _is_table_of_tables(value: Any) -> bool:
    return isinstance(value, dict) and bool(value) and all(
        isinstance(v, dict) for v in value.values())


def _lines(table: dict, prefix: str = "") -> list[str]:
    """``key = value`` lines of a table, a table of tables with dotted keys."""
    lines = []
    for key, value in table.items():
        if _is_table_of_tables(value):
            lines += _lines(value, f"{prefix}{_key(key)}.")
        else:
            lines.append(f"{prefix}{_key(key)} = {_value(value)}")
    return lines


def dumps(table: dict) -> str:
    """The TOML text of a table: its sections, then arrays of tables.

    Parameters
    ----------
    table : dict
        A table as :func:`tomllib.loads` returns it: top-level values that are tables
        become ``[sections]`` and lists of tables ``[[entries]]``.

    Returns
    -------
    str
        TOML text that :func:`tomllib.loads` reads back to an equal table.

    Examples
    --------
    >>> import tomllib
    >>> table = {"bearing": {"clearance": 1e-05, "type": "wave"},
    ...          "tolerance": {"bearing": {"clearance": {"tol": "+/-2 um"}}}}
    >>> print(dumps(table))
    [bearing]
    clearance = 1e-05
    type = "wave"
    <BLANKLINE>
    [tolerance]
    bearing.clearance = { tol = "+/-2 um" }
    <BLANKLINE>
    >>> tomllib.loads(dumps(table)) == table
    True
    """
    top = [f"{_key(k)} = {_value(v)}" for k, v in table.items()
           if not isinstance(v, dict) and not _is_array_of_tables(v)]
    blocks = ["\n".join(top)] if top else []
    for key, value in table.items():
        if isinstance(value, dict):
            blocks.append("\n".join([f"[{_key(key)}]", *_lines(value)]))
    for key, value in table.items():
        if _is_array_of_tables(value):
            blocks += ["\n".join([f"[[{_key(key)}]]", *_lines(entry)]) for entry in value]
    return "\n\n".join(blocks) + "\n"


def _is_array_of_tables(value: Any) -> bool:
    return isinstance(value, list) and bool(value) and all(isinstance(v, dict) for v in value)
