"""The version of derivation: the one place it is written (the package face and the build read it)."""

__version__ = "0.1.0"
