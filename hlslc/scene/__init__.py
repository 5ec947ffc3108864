"""Scenes: scene files, specialization plans, renderers and frame resources (issue 12).

Modules, in the order a render goes through them: `schema` (TOML -> checked Scene; `locate`
finds each key's line for errors), `meshes` (the built-in meshes), `specialize` (Scene ->
Plan: defines, folded constants, culling), `render` (GL and NumPy renderers), `frames`
(frame resources with dirty flags and fences), `images` (PNG/GIF, diff heatmaps),
`command` (`hlslc render`).  Nothing here is imported by the compiler itself.
"""
