"""Image files for `hlslc render`: PNG, a PNG sequence or an animated GIF, and diff heatmaps.

Stage: output.  Written through Pillow.  `write_frames` never overwrites a file the user
gave as an input (the scene, the shader, the `--diff` image); `diff_heatmap` compares two
8-bit images per pixel in 8-bit steps (the largest channel difference) and colours it from
black (equal) through red to yellow/white (the largest difference, or 8 steps, whichever is
larger, so a near-identical pair does not look alarming).
"""

from __future__ import annotations

import os

import numpy as np

from hlslc.scene.render import to_rgba8


def _pil():
    try:
        from PIL import Image
    except ImportError as exc:  # pragma: no cover -- a dependency of the package
        raise RuntimeError("image output needs Pillow (pip install pillow)") from exc
    return Image


def frame_paths(output: str, frames: int) -> list[str]:
    """Where each frame goes: one file, a GIF holding all, or out_0000.png, out_0001.png ..."""
    if frames == 1 or output.lower().endswith(".gif"):
        return [output]
    stem, ext = os.path.splitext(output)
    return [f"{stem}_{k:04d}{ext or '.png'}" for k in range(frames)]


def write_frames(output: str, images: list[np.ndarray], fps: float) -> list[str]:
    Image = _pil()
    rgb = [Image.fromarray(to_rgba8(im)[..., :3]) for im in images]
    paths = frame_paths(output, len(images))
    if output.lower().endswith(".gif"):
        rgb[0].save(output, save_all=True, append_images=rgb[1:], loop=0,
                    duration=max(1, round(1000.0 / fps)))
    else:
        for path, im in zip(paths, rgb, strict=True):
            im.save(path)
    return paths


def read_rgb8(path: str) -> np.ndarray:
    Image = _pil()
    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"), dtype=np.uint8)


def diff_steps(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per pixel, the largest channel difference of two 8-bit RGB images, in 8-bit steps."""
    return np.abs(a[..., :3].astype(np.int16) - b[..., :3].astype(np.int16)).max(axis=-1)


def diff_heatmap(steps: np.ndarray) -> np.ndarray:
    scale = max(8, int(steps.max()))
    x = np.clip(steps / scale, 0.0, 1.0)
    rgb = np.stack([np.clip(3 * x, 0, 1), np.clip(3 * x - 1, 0, 1), np.clip(3 * x - 2, 0, 1)],
                   axis=-1)
    return np.rint(rgb * 255).astype(np.uint8)


def write_rgb8(path: str, rgb: np.ndarray) -> None:
    _pil().fromarray(rgb).save(path)
