"""`switch`: fallthrough, `default` anywhere, `break`, `continue` of an enclosing loop, nested
loops and switches, attributes, constant-expression labels; both lowering forms (the if-chain
and the fallthrough loop, hlslc/front/statements_switch.py) on NumPy and GL.

Expected values come from `c_switch`-style Python restatements of C's switch semantics written
here by hand (a jump to the matching label, or to `default`, then straight-line execution
until `break`), not from our output.
"""

from __future__ import annotations

import numpy as np
import pytest
from lang_kit import check_all, glsl_valid, module, run_both

from hlslc.diagnostics import CompileError

pytestmark = pytest.mark.gl

FALLTHROUGH = """
int F(int x) {
    int r = 0;
    switch (x) {
        case 0: r = 1; break;
        case 1:
        case 2: r = 2;          // falls into default
        default: r += 10;       // falls into case 5
        case 5: r += 100; break;
        case 2 * 3 + 1: r = -7; // 7: the last group, no break
    }
    return r;
}
"""


def fallthrough_oracle(x: int) -> int:
    r = 0
    if x == 0:
        return 1
    if x in (1, 2):
        r = 2
    if x == 7:
        return -7
    if x not in (0, 1, 2, 5, 7) or x in (1, 2):
        r += 10
    return r + 100


def test_fallthrough_default_in_the_middle():
    x = np.arange(-2, 10, dtype=np.int32)
    outs = run_both(FALLTHROUGH, "F", {"x": x})
    check_all(outs, "return", [fallthrough_oracle(int(v)) for v in x])


CHAIN = """
float F(int x, float a) {
    [flatten] switch (x) {
        case 0: return a;
        case 1: { a *= 2; break; }
        default: a = -a; break;
        case 2: case 3: a += 1; break;
    }
    return a;
}
"""


def test_if_chain_form_without_fallthrough(need_tool, tmp_path):
    x = np.array([0, 1, 2, 3, 4, -1], dtype=np.int32)
    a = np.array([1.5, 1.5, 1.5, 1.5, 1.5, 1.5])
    outs = run_both(CHAIN, "F", {"x": x, "a": a})
    check_all(outs, "return", [1.5, 3.0, 2.5, 2.5, -1.5, -1.5])
    ir_text = module(CHAIN).module
    assert "Loop" not in repr(ir_text.function("F").body)  # no one-trip loop was needed
    ps = CHAIN + "float4 PS(float4 p : SV_Position) : SV_Target { return F((int)p.x, p.y); }"
    glsl = glsl_valid(ps, "PS", "ps_5_0", need_tool, tmp_path)
    assert "else" in glsl


LOOPS = """
int F(int x) {
    int r = 0;
    for (int i = 0; i < 4; ++i) {
        switch (x + i) {
            case 0: r += 1; break;
            case 1: case 2: r += 2;
            case 6: if (i == 2) continue; r += 100; break;
            default:
                for (int k = 0; k < 3; ++k) { if (k == 1) break; r += 1000; }
                r += 10000; break;
            case 4: { r += 7; }
        }
        r *= 2;
    }
    return r;
}
"""


def loops_oracle(x: int) -> int:
    r = 0
    for i in range(4):
        s = x + i
        if s == 0:
            r += 1
        elif s in (1, 2, 6):
            if s in (1, 2):
                r += 2
            if i == 2:
                continue
            r += 100
        elif s == 4:
            r += 7
        else:
            r += 1000 + 10000
        r *= 2
    return r


def test_continue_and_nested_loops_inside_a_fallthrough_switch(need_tool, tmp_path):
    x = np.arange(-3, 9, dtype=np.int32)
    outs = run_both(LOOPS, "F", {"x": x})
    check_all(outs, "return", [loops_oracle(int(v)) for v in x])
    ps = LOOPS + "float4 PS(float4 p : SV_Position) : SV_Target { return F((int)p.x); }"
    glsl_valid(ps, "PS", "ps_5_0", need_tool, tmp_path)


NESTED = """
static const uint KIND = 3u;
uint F(uint x, uint y) {
    uint r = 0;
    [branch] switch (x) {
        case KIND:
            switch (y) { case 0: r = 1; case 1: r += 2; break; default: r = 9; }
            r += 10;
        case 0xFFFFFFFF: r += 100; break;
        case -2: r = 5; break;  // the label converts to uint: 0xFFFFFFFE
        default: r = 77;
    }
    return r;
}
"""


def test_nested_switch_uint_selector_and_converted_labels():
    x = np.array([3, 3, 3, 0xFFFFFFFF, 0xFFFFFFFE, 0], dtype=np.uint32)
    y = np.array([0, 1, 5, 0, 0, 0], dtype=np.uint32)
    outs = run_both(NESTED, "F", {"x": x, "y": y})
    check_all(outs, "return", [113, 112, 119, 100, 5, 77])


def test_divergent_lanes_take_different_groups_in_one_batch():
    src = """
    float F(int x, float a) {
        float r = 0;
        switch (x & 3) { case 0: r = a; case 1: r += 1; break; case 2: r = sqrt(a); break;
                         default: r = -1; }
        return r;
    }"""
    x = np.arange(16, dtype=np.int32)
    a = np.linspace(0, 4, 16)
    outs = run_both(src, "F", {"x": x, "a": a}, dtypes=("float64",))
    want = [[a[i] + 1, 1.0, np.sqrt(a[i]), -1.0][i & 3] for i in range(16)]
    check_all(outs, "return", want, exact=False, rtol=2e-7)  # GL: float32 sqrt, 2.5+2 ULP


@pytest.mark.parametrize(("body", "message"), [
    ("switch (x) { case 1: break; case 1: break; }", "duplicate case value '1'"),
    ("switch (x) { default: break; default: break; }", "multiple default labels"),
    ("switch (x) { case y: break; }", "case label is not a constant integer expression"),
    ("switch (1.5) { case 1: break; }", "switch condition type 'float' requires an integer"),
    ("switch (x) { case 1.5: break; }", "case label is not a constant integer expression"),
    ("switch (x) { x = 1; case 1: break; }", "before its first 'case' label"),
    ("switch (x) { case 1: continue; }", "'continue' outside of a loop"),
])
def test_errors(body, message):
    src = f"int F(int x, int y) {{ {body} return 0; }}"
    with pytest.raises(CompileError) as e:
        module(src)
    assert message in str(e.value)
    assert "lang.hlsl:1:" in str(e.value)


def test_every_path_returns_through_a_fallthrough_switch():
    src = """
    int F(int x) {
        switch (x) { case 0: return 1; case 1: x += 5; default: return x * 2; }
    }"""
    x = np.array([0, 1, 2, -3], dtype=np.int32)
    check_all(run_both(src, "F", {"x": x}), "return", [1, 12, 4, -6])


SHARED_SCOPE = """
int F(int s) {
    int r = 0;
    switch (s) {
    case 0: int x = 1; r = x;
    case 1: x += 2; r += x; break;
    case 2: const int k = 5; r = k;
    case 3: r += k * 10; break;
    default: int y = 3; r = y; break;
    }
    return r;
}
"""


def c_shared_scope(s: int) -> int:
    """C's rule, by hand: one scope for the whole body; a group entered by its own label
    skips the initializers above it (the IR's uninitialised locals are zero)."""
    x = k = 0
    r = 0
    if s == 0:
        x = 1
        r = x
    if s in (0, 1):
        x += 2
        r += x
        return r
    if s == 2:
        k = 5
        r = k
    if s in (2, 3):
        return r + k * 10
    return 3


def test_a_declaration_is_visible_in_the_following_groups(need_tool, tmp_path):
    s = np.arange(-1, 6, dtype=np.int32)
    check_all(run_both(SHARED_SCOPE, "F", {"s": s}), "return",
              [c_shared_scope(int(v)) for v in s])
    ps = SHARED_SCOPE + "float4 PS(float4 p : SV_Position) : SV_Target { return F((int)p.x); }"
    glsl_valid(ps, "PS", "ps_5_0", need_tool, tmp_path)


def test_shared_scope_in_the_if_chain_form():
    src = """
    int F(int s) {
        switch (s) {
        case 0: int t = 4; return t;
        case 1: t = 7; return t * 2;
        default: return t;
        }
    }"""
    s = np.array([0, 1, 2], dtype=np.int32)
    check_all(run_both(src, "F", {"s": s}), "return", [4, 14, 0])
    assert "Loop" not in repr(module(src).module.function("F").body)


def test_a_group_variable_unused_later_stays_in_its_group():
    src = """
    int F(int s) {
        int r = 0;
        switch (s) { case 0: int a = 2; r = a; break; default: r = 1; break; }
        return r;
    }"""
    body = module(src).module.function("F").body
    switch_if = next(st for st in body.stmts if type(st).__name__ == "If")
    assert type(switch_if.then.stmts[0]).__name__ == "Declare"  # not hoisted
    check_all(run_both(src, "F", {"s": np.array([0, 3], dtype=np.int32)}), "return", [2, 1])


def test_redeclaring_in_a_later_group_is_a_redefinition():
    src = "int F(int s) { switch (s) { case 0: int x = 1; break; case 1: int x = 2; break; } " \
          "return 0; }"
    with pytest.raises(CompileError) as e:
        module(src)
    assert "redefinition of 'x'" in str(e.value)


def test_nested_blocks_in_a_group_are_still_scopes():
    src = "int F(int s) { switch (s) { case 0: { int x = 1; } case 1: return x; } return 0; }"
    with pytest.raises(CompileError) as e:
        module(src)
    assert "use of undeclared identifier 'x'" in str(e.value)
