"""Runtimes: execute emitted code (`gl` on an OpenGL driver, `np` with NumPy)."""
