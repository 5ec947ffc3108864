"""Float64 oracles for the matrix cases, in HLSL's math order (written from the HLSL rules,
never from hlslc): a floatRxC has R rows and C columns, `M[i]` is row i, `mul(v, M)` treats
v as a row vector (NumPy `v @ M`), `mul(M, v)` as a column vector (`M @ v`), `mul(A, B)` is
the matrix product `A @ B`, and `(floatRxC)M` keeps the upper-left block.  Lanes lead."""

import numpy as np


def row_times(v, m):
    return np.einsum("ni,nij->nj", v, m)


def times_column(m, v):
    return np.einsum("nij,nj->ni", m, v)


def product(a, b):
    return a @ b


def row_of(m, i):
    return m[np.arange(m.shape[0]), np.asarray(i).astype(int)]


def upper_left_3x3(m):
    return m[:, :3, :3]


def componentwise(a, b):
    return {"prod": a * b, "sum": a + b, "scaled": a * 2.0}


def uniform_row_times(v, m):
    """mul(v, M) with M a uniform (no lane axis)."""
    return v @ np.asarray(m, dtype=np.float64)


def uniform_times_column(v, m):
    return v @ np.asarray(m, dtype=np.float64).T


def transform_chain(p, world, view_proj):
    """mul(mul(float4(p, 1), W), VP): Luna's row-vector chain."""
    h = np.concatenate([p, np.ones(p.shape[:-1] + (1,))], axis=-1)
    return h @ np.asarray(world, dtype=np.float64) @ np.asarray(view_proj, dtype=np.float64)
