"""The precompiled regular expressions of the command line's start-up
(hlslc/commands/regexes.py and its generated hlslc/commands/_regexes.py).

Each stored entry must be exactly what `re`'s own compiler makes of its pattern on this
Python, and a seeded pattern must match as a freshly compiled one does; the patterns a
`compile --target glsl` process meets must all be stored (else its start-up silently pays for
compiling them again: regenerate with `python -m hlslc.commands.regexes`).
"""

from __future__ import annotations

import _sre
import re
import sys
from re import _compiler

from hlslc.commands import _regexes, regexes

SAME_ENGINE = (_regexes.PYTHON == tuple(sys.version_info[:2]) and _regexes.MAGIC == _sre.MAGIC
               and _regexes.CODESIZE == _sre.CODESIZE)
SAMPLES = ("", "float4 x = 1.5f; // c\n", "#define A(b) b##1\n", "0x1fu 1e-3 ._m01 _11",
           "\\\n/* x */ \"s\\\"t\" 'c'", "  -A-O  ", '{"a": [1, 2.5e3, "x\\u00e9"]}',
           "b12 B3 name_1 ", "\n\n\n\n", "%(key)s %5.2f %%")


def test_the_entries_are_what_re_compiles_here():
    if not SAME_ENGINE:  # another Python: seeding must stand aside, not guess
        assert regexes.seed() == 0
        return
    assert _regexes.ENTRIES
    for entry in _regexes.ENTRIES:
        assert regexes.compiled_form(entry[0], entry[1]) == entry, entry[0]


def test_seeded_patterns_match_as_compiled_ones():
    regexes.seed()
    for pattern, flags, *_ in _regexes.ENTRIES:
        seeded = re.compile(pattern, flags)
        fresh = _compiler.compile(pattern, flags)
        assert (seeded.pattern, seeded.flags, seeded.groups, seeded.groupindex) == (
            fresh.pattern, fresh.flags, fresh.groups, fresh.groupindex)
        for text in SAMPLES:
            for pos in range(len(text) + 1):
                a, b = seeded.match(text, pos), fresh.match(text, pos)
                assert (a and (a.span(), a.groups(), a.lastgroup)) == (
                    b and (b.span(), b.groups(), b.lastgroup)), (pattern, text, pos)
            assert [m.span() for m in seeded.finditer(text)] == [
                m.span() for m in fresh.finditer(text)]


def test_the_compile_path_patterns_are_all_stored():
    if not SAME_ENGINE:
        return
    stored = {(e[0], e[1]) for e in _regexes.ENTRIES}
    missing = [p for p in regexes.collect(only_compile_glsl=True) if p not in stored]
    assert not missing, ("patterns compiled at start-up but not stored; run "
                         f"`python -m hlslc.commands.regexes`: {missing}")
