"""Spinlab: spin-decay fitting and attitude-dynamics simulation for mission analysts."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("spinlab")
except PackageNotFoundError:  # running from a source tree without an install
    __version__ = "0.0.0"
