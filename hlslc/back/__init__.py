"""Backends: IR -> target text (GLSL in `glsl`, NumPy in `numpy`)."""
