"""hlslc: an HLSL transpiler (to GLSL and NumPy) and conformance harness.

Stages, in order: `preprocess` -> `front.parser` -> `front.lower` -> `ir` -> `passes` ->
`back.glsl` / `back.numpy` -> `run.gl` / `run.np`.  `hlslc.compiler` ties them together.

Shipped with the code: the reference shading library, the package `hlslc.reference`, and the
conformance case files, the folder `conformance_cases()`.  The repository keeps both at its
top level (`reference/`, `conformance/cases/`); an install (wheel or editable) maps them under
hlslc's name (setup.py), and a checkout that is merely on sys.path gets the same names from
`_CheckoutFinder` below.  Nothing here may import more than `os`/`sys`: every `hlslc` process
imports this module first.
"""

import os as _os
import sys as _sys

__version__ = "0.1.0"


def _checkout_root() -> str | None:
    """The repository root when this package runs from a source checkout, else None."""
    root = _os.path.dirname(_os.path.dirname(_os.path.abspath(__file__)))
    return root if _os.path.isfile(_os.path.join(root, "setup.py")) and _os.path.isfile(
        _os.path.join(root, "reference", "__init__.py")) else None


class _CheckoutFinder:
    """Imports `hlslc.reference` from a checkout's top-level reference/ folder.  Consulted
    only after the normal finders (an install has hlslc/reference itself, and an editable
    install's own finder maps it), so it matters only for an uninstalled checkout."""

    @staticmethod
    def find_spec(name, path=None, target=None):
        if name != "hlslc.reference":
            return None
        root = _checkout_root()
        if root is None:
            return None
        from importlib.machinery import PathFinder

        return PathFinder.find_spec(name, [root])  # finds root/reference as hlslc.reference


_sys.meta_path.append(_CheckoutFinder)


def conformance_cases() -> str:
    """The folder of the conformance case files (`<area>/<name>.hlsl`): hlslc/conformance/cases
    when installed, the repository's conformance/cases in a checkout or editable install."""
    installed = _os.path.join(_os.path.dirname(_os.path.abspath(__file__)), "conformance", "cases")
    if _os.path.isdir(installed):
        return installed
    root = _checkout_root()
    return _os.path.join(root, "conformance", "cases") if root else installed
