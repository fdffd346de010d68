"""Warpbench's validation engine for sampling code written in Python.

chi2 tests of warps and BSDFs given as vectorised numpy callables, the
BSDF checks of `warpbench check`, image comparison with the verdict of
`warpbench diff`, and the built-in warps and BSDFs. See docs/python.md.
"""
from ._warpbench import *  # noqa: F401,F403
from ._warpbench import __doc__ as _engine_doc  # noqa: F401
