"""Which files the wheel holds; every other piece of metadata is in pyproject.toml.

hlslc's own packages, plus two folders at the top of the repository installed under hlslc's
name, so that no generic top-level name (`reference`, `conformance`) lands in site-packages:

- `reference/` -> the package `hlslc.reference`: the shading library (HLSL sources, float64
  oracles, the reference scene and scene files);
- `conformance/cases/` -> the folder `hlslc/conformance/cases` (data: case files and their
  oracle scripts), where an installed `hlslc conform` finds them (`hlslc.conformance_cases`).

The two keep their relative places, so a case's `source = "../../../reference/X.hlsl"` works
from a checkout and from an install alike.  pyproject.toml cannot say this (its `packages.find`
names a package after its folder), and a fixed list there would drop every subpackage added
later; `find_packages` here cannot forget one.  In a checkout that is not installed,
`hlslc/__init__.py` maps `hlslc.reference` to `reference/` the same way.
"""

from setuptools import find_packages, setup

setup(
    packages=[*find_packages(include=["hlslc", "hlslc.*"]), "hlslc.reference",
              "hlslc.conformance.cases"],
    package_dir={"hlslc.reference": "reference", "hlslc.conformance.cases": "conformance/cases"},
)
