"""The version of stabkit (as in ``pyproject.toml``)."""

__version__ = "0.1.0"
