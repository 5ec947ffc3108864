"""The conformance harness: case files, executors, judging, reports and `hlslc conform`.

Stage: conformance (after the runtimes).  One case file (`conformance/cases/<area>/NAME.hlsl`,
format in docs/conformance.md) is loaded by `case`, fed inputs by `generators`, run by
`executors` (our NumPy and GL backends, and the glslang + SPIRV-Cross witness in `witness`),
judged by `compare`, and folded into a `runner.CaseResult`; `kinds` runs cbuffer-packing and
image cases; `report` writes the JSON and HTML reports; `cli` is the command.

The unit of work is `runner.run_case(case, executor_id, seed) -> CaseResult`, a pure function of
the case file, the executor and the seed, so processes (`-j`), shards and pytest can spread it.
"""
