"""The version of this pml (from the installed distribution's metadata)."""

from importlib.metadata import PackageNotFoundError
from importlib.metadata import version as _version

try:
    __version__ = _version("pymodelica_lite")
except PackageNotFoundError:  # running from a source checkout without installation
    __version__ = "0.1.0+src"
