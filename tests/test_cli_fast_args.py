"""The `compile` fast path of the command line (`cli._plain_compile_args`) against argparse.

A plain `compile` command line is read without argparse (start-up time); whatever it reads
must be exactly what argparse makes of the same arguments, and anything unusual must be left
to argparse (None).  argparse is the oracle here: the same parser `hlslc` builds.
"""

from __future__ import annotations

import pytest

from hlslc import cli

PLAIN = [
    ["compile", "a.hlsl"],
    ["compile", "a.hlsl", "-E", "PS", "-T", "ps_5_0"],
    ["compile", "-E", "PS", "a.hlsl", "-T", "ps_5_0", "--target", "ir", "-o", "out.ir"],
    ["compile", "a.hlsl", "-D", "A", "-D", "B=2", "-U", "C", "-I", "inc", "-I", "more"],
    ["compile", "a.hlsl", "--allow-any-include", "-Zpr", "--target", "glsl",
     "--glsl-version", "450", "--remap-depth"],
    ["compile", "a.hlsl", "-Zpc", "--target", "numpy", "--fp", "ieee", "-o", ""],
    ["compile", "a.hlsl", "-E", "x", "-E", "y", "-o", "o1", "-o", "o2"],  # last one wins
    ["compile", "compile"],  # a file may be called anything
]

LEFT_TO_ARGPARSE = [
    [],
    ["compile"],
    ["layout", "a.hlsl"],
    ["--version"],
    ["compile", "a.hlsl", "-h"],
    ["compile", "a.hlsl", "--help"],
    ["compile", "a.hlsl", "b.hlsl"],
    ["compile", "a.hlsl", "-E"],
    ["compile", "a.hlsl", "-o", "-"],
    ["compile", "a.hlsl", "-E", "-T"],
    ["compile", "a.hlsl", "--tar", "ir"],  # an abbreviation
    ["compile", "a.hlsl", "--target=ir"],
    ["compile", "a.hlsl", "-DNAME"],
    ["compile", "a.hlsl", "--target", "spirv"],
    ["compile", "a.hlsl", "--glsl-version", "460"],
    ["compile", "a.hlsl", "--glsl-version", "x"],
    ["compile", "a.hlsl", "-Zpc", "-Zpr"],
    ["compile", "--", "a.hlsl"],
    ["compile", "-"],
    ["compile", "a.hlsl", "--no-such-flag"],
]


@pytest.mark.parametrize("argv", PLAIN, ids=" ".join)
def test_plain_command_lines_read_as_argparse_reads_them(argv):
    fast = cli._plain_compile_args(argv)
    assert fast is not None
    assert vars(fast) == vars(cli.build_parser(argv).parse_args(argv))
    assert vars(fast) == vars(cli.build_parser().parse_args(argv))


@pytest.mark.parametrize("argv", LEFT_TO_ARGPARSE, ids=" ".join)
def test_anything_else_is_left_to_argparse(argv):
    assert cli._plain_compile_args(argv) is None


def test_defaults_are_fresh_lists():
    a = cli._plain_compile_args(["compile", "a.hlsl", "-D", "X"])
    b = cli._plain_compile_args(["compile", "a.hlsl"])
    assert a.defines == ["X"] and b.defines == []
    assert a.defines is not b.defines
