"""Case-local oracles for the --fast cases: float64 restatements of what each rewritten
expression means, from `reference/oracles.py` (none of them uses hlslc)."""

from hlslc.reference import oracles


def half_vector(a, b):
    """normalize(a + b), the half vector, in float64 of the given inputs."""
    return oracles.normalize(oracles._f64(a) + oracles._f64(b))
