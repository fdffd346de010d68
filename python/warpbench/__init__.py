"""Warpbench's validation engine for sampling code written in Python.

chi2 tests of warps and BSDFs given as vectorised numpy callables, the
BSDF checks of `warpbench check`, image comparison with the verdict of
`warpbench diff`, and the built-in warps and BSDFs. See docs/python.md.
"""
import numpy as _numpy

# Debian 12's pybind11 (2.10) predates numpy 2: with numpy 2 the module
# loads but misreads arrays (measured: every row of a batch read as the
# first), so it refuses to load rather than give wrong numbers.
if int(_numpy.__version__.split(".")[0]) >= 2:
    raise ImportError(f"warpbench needs numpy 1.x (this Python has numpy {_numpy.__version__}; the module's pybind11 "
                      "2.10 does not support numpy 2): use Debian's python3-numpy or pip install 'numpy<2'")

from ._warpbench import *  # noqa: F401,F403,E402
