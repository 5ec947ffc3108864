"""Identifier safety of the emitted NumPy module: HLSL names can never reach Python.

Hostile names (Python keywords, builtins, dunders, the emitted module's own names) are used as
HLSL variables, parameters, functions, struct fields, cbuffer members and globals; the module
must work and its source, parsed with `ast`, may only read names it defines itself, its
parameters and locals, and `rt`; attributes are only ever taken on `rt`.  The property test
builds IR by hand (no front end involved) from generated identifiers.
"""

from __future__ import annotations

import ast
import builtins
import keyword

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from hlslc.back.numpy import emit_numpy
from hlslc.back.numpy_names import UnsafeName, check_ident, number_literal
from hlslc.ir import nodes as ir
from hlslc.ir import types as T
from hlslc.run.np import exec_source, load_function

HOSTILE = ["lambda", "import", "exec", "__class__", "np", "self", "True", "None", "rt", "g",
           "m", "rv", "t1", "m2", "kf_1p0", "z_1", "f_f", "v_x", "init_globals", "FP",
           "__builtins__", "__import__", "eval", "print", "open", "os", "sys", "getattr",
           "__dict__", "__init__", "_", "__", "yield", "await", "nonlocal", "del", "pass"]


def check_module_names(src: str) -> None:
    """Every Name read in `src` is bound by the module, a function's parameters or locals,
    or is `rt`; every attribute is taken on `rt`."""
    tree = ast.parse(src)
    module_names = {"rt"}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            module_names.add(node.name)
        elif isinstance(node, ast.Assign):
            for t in node.targets:
                module_names.update(n.id for n in ast.walk(t) if isinstance(n, ast.Name))
    builtin_names = set(dir(builtins))
    doc = tree.body[0].value if tree.body and isinstance(tree.body[0], ast.Expr) else None
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute):
            assert isinstance(node.value, ast.Name) and node.value.id == "rt", ast.dump(node)
            assert not node.attr.startswith("_"), node.attr
        if isinstance(node, ast.FunctionDef):
            local = {a.arg for a in node.args.args}
            for n in ast.walk(node):
                if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Store):
                    local.add(n.id)
            for n in ast.walk(node):
                if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load):
                    assert n.id in local or n.id in module_names, n.id
                    assert n.id not in builtin_names or n.id in local | module_names, n.id
        if isinstance(node, (ast.Import, ast.ImportFrom, ast.Lambda, ast.Global,
                             ast.Nonlocal, ast.ClassDef)):
            raise AssertionError(f"forbidden construct {type(node).__name__}")
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and node is not doc:
            assert node.value in ("d3d", "ieee", "#n", "#discard", "#u") or check_ident(node.value)


def _hostile_source() -> str:
    fields = "\n".join(f"    float {n};" for n in ["__class__", "lambda", "self", "True", "rt"])
    return f"""
struct exec {{
{fields}
}};
cbuffer import {{ float3 np; float __builtins__; }};
static const float print = 2.0f;
float __import__(float eval, exec open) {{
    float None = eval * open.lambda + open.__class__;
    if (None > open.self) return None * print;
    return open.True + np.x + __builtins__ + open.rt;
}}
float4 main(float yield, exec os) : SV_Target {{
    float rv = __import__(yield, os);
    float m = rv + 1;
    float g = m * 2;
    return float4(rv, m, g, np.y);
}}
"""


def test_hostile_names_compile_and_run():
    from hlslc.compiler import Options, compile_source

    module = compile_source(_hostile_source(), "<hostile>", Options()).module
    src = emit_numpy(module)
    check_module_names(src)
    ev = load_function(module, "main", dtype="float64")
    n = 5
    x = np.arange(n, dtype=np.float64)
    inputs = {"yield": x}
    for f in ["__class__", "lambda", "self", "True", "rt"]:
        inputs[f"os.{f}"] = np.full(n, {"__class__": 1.0, "lambda": 2.0, "self": 3.0,
                                        "True": 4.0, "rt": 5.0}[f])
    out = ev(inputs, {"np": [10.0, 20.0, 30.0], "__builtins__": 100.0})["return"]
    none = x * 2.0 + 1.0
    want_rv = np.where(none > 3.0, none * 2.0, 4.0 + 10.0 + 100.0 + 5.0)
    np.testing.assert_array_equal(out[:, 0], want_rv)
    np.testing.assert_array_equal(out[:, 1], want_rv + 1)
    np.testing.assert_array_equal(out[:, 2], (want_rv + 1) * 2)
    np.testing.assert_array_equal(out[:, 3], 20.0)


def test_emitted_namespace_has_no_builtins():
    ns = exec_source("x = rt.const('f', 1.0)\n")
    assert ns["__builtins__"] == {}
    with pytest.raises(NameError):
        exec_source("y = open('/etc/passwd')\n")


@pytest.mark.parametrize("bad", ["a b", "a-b", "1a", "é", "a\nimport os", "", "a.b", "x;y"])
def test_non_identifiers_are_refused(bad):
    with pytest.raises(UnsafeName):
        check_ident(bad)


@pytest.mark.parametrize("bad", ["1", 1.5j, None, "nan", np.float32(1.0), object()])
def test_only_exact_python_numbers_become_literals(bad):
    with pytest.raises(UnsafeName):
        number_literal(bad)


# --- property: generated identifiers never escape ---------------------------------------------

_POOL = (HOSTILE + list(keyword.kwlist) + [n for n in dir(builtins) if n.isidentifier()][:80]
         + ["__" + n + "__" for n in ("class", "dict", "globals", "code", "subclasses")])
IDENTS = st.one_of(st.sampled_from(_POOL), st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,12}",
                                                         fullmatch=True))


def _ir_module(names: list[str]) -> ir.Module:
    """float fn(float p0, S p1) { float l = p0 * p1.f0; if (l > u) l = l + s; return l; }
    with every name taken from `names` (function, params, local, struct, field, uniform,
    static, cbuffer)."""
    fn_name, p0, p1, local, sname, field, uname, static, cbname = names
    f32 = T.FLOAT
    struct = T.Struct(sname, (T.Field(field, f32),))
    uvar = ir.Var(uname, f32, ir.VarKind.UNIFORM, const=True, cbuffer=cbname)
    svar = ir.Var(static, f32, ir.VarKind.STATIC, const=True)
    v0 = ir.Var(p0, f32, ir.VarKind.PARAM)
    v1 = ir.Var(p1, struct, ir.VarKind.PARAM)
    lv = ir.Var(local, f32, ir.VarKind.LOCAL)
    load = ir.Load
    prod = ir.Binary("*", load(v0), ir.Member(load(v1), field, f32), f32)
    body = ir.Block((
        ir.Declare(lv, prod),
        ir.If(ir.Binary(">", load(lv), load(uvar), T.BOOL),
              ir.Block((ir.Assign(load(lv), ir.Binary("+", load(lv), load(svar), f32)),)),
              None),
        ir.Return(load(lv)),
    ))
    sig = ir.Signature(fn_name, (ir.Param(v0), ir.Param(v1)), f32)
    return ir.Module(
        structs=(struct,),
        cbuffers=(ir.CBuffer(cbname, None, (uvar,)),),
        globals=(ir.Global(svar, ir.Literal(f32, 0.5)),),
        functions=(ir.Function(sig, body),),
    )


@settings(max_examples=60)
@given(st.lists(IDENTS, min_size=9, max_size=9).filter(
    lambda ns: len({ns[1], ns[2], ns[3]}) == 3 and ns[5] != "" and ns[6] != ns[7]))
def test_generated_identifiers_never_escape(names):
    module = _ir_module(names)
    src = emit_numpy(module)
    check_module_names(src)
    ev = load_function(module, names[0], dtype="float64")
    p0 = np.array([1.0, 2.0, 3.0])
    out = ev({names[1]: p0, f"{names[2]}.{names[5]}": np.array([1.0, 1.0, 2.0])},
             {names[6]: 1.5})["return"]
    np.testing.assert_array_equal(out, [1.0, 2.5, 6.5])
