"""IR -> a Python module of vectorized NumPy functions (the reference evaluator's code).

Stage: backend (NumPy).  `emit_numpy(module)` returns Python source with one function per HLSL
function, `def f_NAME(g, m, <in and inout parameters>)`, evaluating N lanes at once.  `g` maps
uniform and static global names to values (plus '#n', the lane count, and '#discard');
`m` is the caller's execution mask (None: every lane).  A function returns its value, or a
tuple (value if non-void, then every out/inout parameter in order), or None.  The values are
those of `hlslc.run.np_rt` (lanes on the last axis, lane-invariant values with one lane).

This module holds the module writer and the statement writer (masks, merges, control flow);
`numpy_expr` the expression writer (its base class) and memo sites, `numpy_batch` loops run
with the iteration as an array axis (also a base class), `numpy_uniform` the lane-invariance
and loop-independence analyses, `numpy_names` every name that reaches the text.

Invariants:
* No loop over lanes, ever.  Divergent control flow runs under masks: an `if` on a per-lane
  condition runs each side (skipped when its mask is empty) and merges; loops run until no
  lane is active; return/break/continue/discard retire lanes from the current mask.
* A condition proven lane-invariant (by `numpy_uniform.Uniformity`: it reads only uniforms, statics,
  literals and locals assigned such values outside divergent code) becomes a plain Python
  `if`/`for`, so `for (i = 0; i < NUM_LIGHTS; ++i)` costs nothing per lane.
* Assignments merge with the mask only when some lane that is inactive here will read the
  variable again (it is declared outside a divergent construct that parks lanes); lanes that
  returned never read locals again, so code after `if (d > r) return 0;` runs unmasked.
* A lane-invariant loop whose iterations are independent except for `r = r + e` reductions
  (proved by `numpy_uniform.batch_plan`) may run its body once with the iteration as an array
  axis (`numpy_batch`; opt-in, `BATCH_LOOPS`), with the plain loop's results bit for bit.
* Maximal lane-invariant expressions and lane-invariant calls are memoized per evaluator call
  (`ExprWriter._memo`, the cache `g['#u']`), keyed by the identity of what they read;
  they are evaluated where they stand, so the cache changes no value, only how often.
* The finished text goes through `numpy_live.add_moves`: a local's load that no later path
  reads is a move (`(v, (v := None))[0]`), so the runtime may write a result into its array
  (`hlslc.run.np_scratch`: only when the reference count proves nothing else holds it).
* Only names from `hlslc.back.numpy_names` and numbers from `number_literal` are spliced into
  the text, so the emitted module is safe to exec whatever the HLSL identifiers are.
* Output is deterministic: names come from source order, never from ids or sets.
"""

from __future__ import annotations

from hlslc.back.numpy_batch import BatchCtx, BatchWriter
from hlslc.back.numpy_expr import ExprWriter
from hlslc.back.numpy_live import add_moves
from hlslc.back.numpy_names import (
    batched_name,
    check_ident,
    const_name,
    func_name,
    key_literal,
    number_literal,
    var_name,
)
from hlslc.back.numpy_uniform import (
    Uniformity,
    batch_plan,
    batch_safe,
    contains,
    discarding,
    memo_params,
    root_var,
    written_statics,
)
from hlslc.ir import nodes as ir
from hlslc.ir.types import (
    Array,
    Buffer,
    Scalar,
    ScalarKind,
    Struct,
    Type,
    array_base,
    scalar_of,
    value_shape,
)
from hlslc.ir.walk import statements
from hlslc.record import Record, field
from hlslc.source import Span

_KIND_CODE = {ScalarKind.BOOL: "b", ScalarKind.INT: "i", ScalarKind.UINT: "u",
              ScalarKind.HALF: "f", ScalarKind.FLOAT: "f", ScalarKind.DOUBLE: "f"}

# Mask states besides None (every lane) and a variable name.
NONE_ACTIVE = "<no lane>"  # statically no active lane, Python control continues
EXITED = "<exited>"  # Python control left (return/break/continue emitted)


# Loops whose iterations are independent (numpy_uniform.batch_plan) may run with the iteration
# as an array axis (numpy_batch).  Off by default: on the reference PS it measured no faster
# than the plain loops (docs/performance.md, both columns), at float64 with many lights slower.
# Read when a module is emitted (`hlslc.run.np` caches the text per module object).
BATCH_LOOPS = False


def emit_numpy(module: ir.Module, *, fp: str = "d3d") -> str:
    """The Python source of `module` for the NumPy runtime (see the module docstring)."""
    if fp not in ("d3d", "ieee"):
        raise ValueError(f"fp must be 'd3d' or 'ieee', not {fp!r}")
    from hlslc.passes.pipeline import prepare
    from hlslc.passes.thread_groups import check_lanes

    check_lanes(module, "the numpy backend")
    return _ModuleWriter(prepare(module, "numpy"), fp).write()


def emit_for_cli(module: ir.Module, args) -> str:
    return emit_numpy(module, fp=getattr(args, "fp", None) or "d3d")


def function_loops(fn: ir.Function) -> list[ir.Loop]:
    """The loops of `fn` in source order: `rt.runaway(function, k)` names the k-th."""
    return [s for s in statements(fn.body) if isinstance(s, ir.Loop)]


def loop_span(module: ir.Module, function: str, loop: int) -> Span | None:
    """The HLSL span of the loop a `LoopLimitError(function, loop)` names."""
    for fn in module.functions:
        if func_name(fn.sig.name, fn.sig.overload) == function:
            loops = function_loops(fn)
            return loops[loop].span if loop < len(loops) else None
    return None


def kind_code(t: Type) -> str:
    return _KIND_CODE[scalar_of(t).kind]


# --- module ------------------------------------------------------------------------------------


class _ModuleWriter:
    def __init__(self, module: ir.Module, fp: str) -> None:
        self.module = module
        self.fp = fp
        self.consts: dict[tuple[str, object], str] = {}
        self.const_lines: list[str] = []
        self.zeros: dict[Type, str] = {}
        self.zero_lines: list[str] = []
        self.written_statics = written_statics(module)
        self.discarding = discarding(module)
        self.memo_params = memo_params(module, self.written_statics, self.discarding)
        self.sites = 0  # memo sites, numbered in emission order (deterministic)
        self.batch_safe = batch_safe(module, self.written_statics)
        self.batched_lines: list[str] = []
        self.batched_names: dict[str, str] = {}
        # Functions a batched loop calls, in the order first asked for: their `bf_*` copies.
        self.batched_fns: dict[int, ir.Function] = {}
        self.by_sig = {id(f.sig): f for f in module.functions}

    def write(self) -> str:
        bodies: list[str] = []
        gw = _FunctionWriter(self, None)
        bodies.append(gw.write_globals(self.module.globals))
        for fn in self.module.functions:
            bodies.append(_FunctionWriter(self, fn).write())
        done = 0
        while done < len(self.batched_fns):  # writing a copy may ask for its callees' copies
            fn = list(self.batched_fns.values())[done]
            bodies.append(_FunctionWriter(self, fn, batched=True).write())
            done += 1
        head = [
            f'"""NumPy module generated by hlslc (fp mode {self.fp}); do not edit.',
            "",
            "Each f_NAME(g, m, ...) evaluates one HLSL function over a chunk of lanes; see",
            'docs/numpy.md for the value representation."""',
            "",
            f"FP = {self.fp!r}",
            "",
        ]
        parts = head + self.const_lines + self.zero_lines + self.batched_lines
        return add_moves("\n".join(parts) + "\n\n\n" + "\n\n\n".join(bodies) + "\n")

    def const(self, t: Type, value) -> str:
        kind = kind_code(t)
        if kind == "f":
            value = float(value)
        elif kind == "b":
            value = bool(value)
        else:
            value = int(value)
        key = (kind, value if kind != "f" else repr(value))
        name = self.consts.get(key)
        if name is None:
            name = const_name(kind, value)
            self.consts[key] = name
            self.const_lines.append(f"{name} = rt.const({kind!r}, {number_literal(value)})")
        return name

    def batched(self, name: str) -> str:
        """The module-level copy of constant or zero value `name` with lanes (1, 1)."""
        b = self.batched_names.get(name)
        if b is None:
            b = batched_name(name)
            self.batched_names[name] = b
            self.batched_lines.append(f"{b} = rt.ax({name})")
        return b

    def batched_callee(self, sig: ir.Signature) -> str:
        """The name of the two-lane-axis copy of `sig`'s function (written by `write`)."""
        self.batched_fns.setdefault(id(sig), self.by_sig[id(sig)])
        return batched_name(func_name(sig.name, sig.overload))

    def zero(self, t: Type) -> str:
        """A module-level zero value of `t` (shared: values are never changed in place)."""
        name = self.zeros.get(t)
        if name is not None:
            return name
        if isinstance(t, Struct):
            code = "{" + ", ".join(f"{key_literal(f.name)}: {self.zero(f.type)}"
                                   for f in t.fields) + "}"
        elif isinstance(t, Array) and array_base(t).__class__ is Struct:
            code = "[" + ", ".join([self.zero(t.element)] * t.length) + "]"
        else:
            shape = value_shape(t)
            code = f"rt.zeros({kind_code(array_base(t))!r}, {shape!r})"
        name = f"z_{len(self.zeros) + 1}"
        self.zeros[t] = name
        self.zero_lines.append(f"{name} = {code}")
        return name




class _LoopCtx(Record, frozen=False):
    varying: bool
    div_inside: int  # div_depth of the loop's own level
    mask_var: str | None  # the running loop mask (None: the loop never changes the mask)
    cont_var: str | None = None
    exit_var: str | None = None
    step: ir.Block | None = None
    loop: ir.Loop | None = None


class _FunctionWriter(BatchWriter, ExprWriter, Record, frozen=False):
    mw: _ModuleWriter
    fn: ir.Function | None
    lines: list[str] = field(default_factory=list)
    indent: int = 1
    names: dict[int, str] = field(default_factory=dict)
    serials: dict[str, int] = field(default_factory=dict)
    depth_of: dict[int, int] = field(default_factory=dict)
    out_params: set[int] = field(default_factory=set)
    depth: int = 0
    mask: str | None = None
    div_depth: int = 0
    park_level: int = -1
    retired: bool = False
    uses_rv: bool = False
    temps: int = 0
    loops: list[_LoopCtx] = field(default_factory=list)
    batched: bool = False  # writing the `bf_*` copy (lanes (K, L)) of the function
    bmode: BatchCtx | None = None  # see hlslc.back.numpy_batch
    loop_numbers: dict[int, int] | None = None  # id(Loop) -> its number in function_loops

    def __post_init__(self) -> None:
        if self.batched:
            self.bmode = BatchCtx("g")
        self.u = Uniformity(self.fn, self.mw.written_statics)
        # The memo analysis: what may be computed once per evaluator call (see `_memo`).
        self.mu = None
        self.memo_ok = False
        self.uses_memo = False
        if self.fn is not None:
            self.mu = Uniformity(self.fn, self.mw.written_statics,
                                 assumed=self.mw.memo_params.get(id(self.fn.sig), frozenset()),
                                 base=self.u, unmemoized=self.mw.discarding)
            self.memo_ok = True

    # -- plumbing --

    def line(self, text: str) -> None:
        self.lines.append("    " * self.indent + text)

    def temp(self, prefix: str = "t") -> str:
        self.temps += 1
        return f"{prefix}{self.temps}"

    def name(self, v: ir.Var) -> str:
        n = self.names.get(id(v))
        if n is None:
            serial = self.serials.get(v.name, 0) + 1
            self.serials[v.name] = serial
            n = var_name(v.name, serial)
            self.names[id(v)] = n
            self.depth_of.setdefault(id(v), self.depth)
        return n

    # -- entry points --

    def write_globals(self, globals_: tuple[ir.Global, ...]) -> str:
        self.lines = ["def init_globals(g):"]
        for gl in globals_:
            value = self.expr(gl.init) if gl.init is not None else self.mw.zero(gl.var.type)
            self.line(f"g[{key_literal(gl.var.name)}] = {value}")
        self.line("return g")
        return "\n".join(self.lines)

    def write(self) -> str:
        sig = self.fn.sig
        params = []
        for p in sig.params:
            n = self.name(p.var)
            self.depth_of[id(p.var)] = 0
            if p.direction is not ir.ParamDir.IN:
                self.out_params.add(id(p.var))
            if p.direction is not ir.ParamDir.OUT:
                params.append(n)
        check_ident(sig.name)
        fname = func_name(sig.name, sig.overload)
        if self.batched:
            fname = batched_name(fname)
        head = f"def {fname}(g, m{''.join(', ' + p for p in params)}):"
        self.lines = [head]
        for p in sig.params:
            if p.direction is ir.ParamDir.OUT:
                self.line(f"{self.name(p.var)} = {self.zero(p.var.type)}")
        body_start = len(self.lines)
        self.mask = "m"
        self.block(self.fn.body, top=True)
        if self.mask is not EXITED:
            self.emit_exit(None)
        if self.uses_rv:
            self.lines.insert(body_start, "    rv = None")
        if self.uses_memo:
            self.lines.insert(1, "    hc = g['#u']  # lane-invariant values of this call")
        return "\n".join(self.lines)

    # -- results --

    def _pack(self, value: str | None) -> str:
        sig = self.fn.sig
        parts = []
        if sig.return_type.hlsl != "void":
            parts.append(value if value is not None else self.zero(sig.return_type))
        parts += [self.name(p.var) for p in sig.params if p.direction is not ir.ParamDir.IN]
        if not parts:
            return "None"
        if len(parts) == 1 and sig.return_type.hlsl != "void":
            return parts[0]
        return "(" + ", ".join(parts) + ("," if len(parts) == 1 else "") + ")"

    def emit_exit(self, value: str | None) -> None:
        """Python-return for every live lane (value None: fall off the end)."""
        sig = self.fn.sig
        if sig.return_type.hlsl != "void":
            if value is None:
                zero = self.zero(sig.return_type)
                value = f"rt.fin(rv, {zero})" if self.uses_rv else zero
            elif self.uses_rv:
                value = f"rt.ret(rv, {self._mask_code()}, {value})"
        self.line(f"return {self._pack(value)}")
        self.mask = EXITED

    def _mask_code(self) -> str:
        return "None" if self.mask is None else self.mask

    # -- statements --

    def block(self, b: ir.Block, top: bool = False) -> None:
        self.depth += 1
        for s in b.stmts:
            if self.mask in (NONE_ACTIVE, EXITED):
                break
            self.stmt(s)
            if self.mask is NONE_ACTIVE and self.div_depth == 0 and self.fn is not None:
                self.emit_exit(None)  # every lane has returned: leave the Python function
        self.depth -= 1

    def stmt(self, s: ir.Stmt) -> None:
        method = getattr(self, "s_" + type(s).__name__)
        method(s)

    def s_Block(self, s: ir.Block) -> None:
        self.block(s)

    def s_Declare(self, s: ir.Declare) -> None:
        n = self.name(s.var)
        self.depth_of[id(s.var)] = self.depth
        value = self.expr(s.init) if s.init is not None else self.zero(s.var.type)
        self.line(f"{n} = {value}")

    def need_merge(self, v: ir.Var) -> bool:
        if self.mask is None:
            return False
        if v.kind is ir.VarKind.STATIC:
            return True
        d = self.depth_of.get(id(v), self.depth)
        return d <= self.park_level or (self.retired and id(v) in self.out_params)

    def s_Assign(self, s: ir.Assign) -> None:
        b = self.bmode
        if b is not None and b.plan is not None and id(s) in b.plan.reductions:
            self._reduce(s, b)
            return
        self.assign(s.target, self.expr(s.value))

    def assign(self, target: ir.Expr, value: str) -> None:
        root = root_var(target)
        if root is None:
            raise ValueError("assignment target is not an l-value")
        if root.kind is ir.VarKind.RESOURCE:  # a store into a RW buffer element
            self._resource_store(target, value)
            return
        mask = self._mask_code() if self.need_merge(root) else None
        if root.kind is ir.VarKind.UNIFORM:
            raise ValueError(f"assignment to uniform '{root.name}'")
        lhs = self._var_ref(root)
        self.line(f"{lhs} = {self._update(target, value, mask)}")

    def _resource_store(self, target: ir.Expr, value: str) -> None:
        """`buf[i] = v` / `buf[i].m.n = v`: always under the mask (a lane that is not active
        must not write), through hlslc.run.np_texture's buf_store."""
        path: list[str] = []
        t = target
        while isinstance(t, ir.Member):
            path.insert(0, t.name)
            t = t.base
        if not isinstance(t, ir.Index) or not isinstance(t.base.type, Buffer) or \
                self.bmode is not None:  # an error when run, not when the module is written
            self.line("rt.unsupported_store()")
            return
        keys = "".join(f"{key_literal(k)}, " for k in path)
        self.line(f"rt.buf_store({self.expr(t.base)}, {self.expr(t.index)}, {value}, "
                  f"{self._mask_code()}, ({keys}))")

    def _update(self, target: ir.Expr, value: str, mask: str | None) -> str:
        """The new value of target's root variable after `target = value` under `mask`."""
        if isinstance(target, ir.Load):
            old = self._var_ref(target.var)
            return f"rt.select({mask}, {value}, {old})" if mask else value
        old = self.expr(target)
        if isinstance(target, ir.Member):
            leaf = f"rt.select({mask}, {value}, {old})" if mask else value
            base = self.expr(target.base)
            return self._update(target.base,
                                f"rt.setf({base}, {key_literal(target.name)}, {leaf})", None)
        if isinstance(target, ir.Swizzle):
            leaf = f"rt.select({mask}, {value}, {old})" if mask else value
            if isinstance(target.base.type, Scalar):
                return self._update(target.base, leaf, None)
            base = self.expr(target.base)
            # `x.c = v` on a local: the statement rebinds x, so its old value dies here unless
            # something else holds it -- `setc_own` checks that and then writes in place.
            own = isinstance(target.base, ir.Load) and target.base.var.kind is \
                ir.VarKind.LOCAL and self.bmode is None
            fn = "setc_own" if own else "setc"
            return self._update(target.base, f"rt.{fn}({base}, {target.components!r}, {leaf})",
                                None)
        if isinstance(target, ir.Index):
            base = self.expr(target.base)
            idx = (str(int(target.index.value)) if isinstance(target.index, ir.Literal)
                   else self.expr(target.index))
            if self.u.uniform(target.index):
                leaf = f"rt.select({mask}, {value}, {old})" if mask else value
                return self._update(target.base, f"rt.seti({base}, {idx}, {leaf})", None)
            return self._update(target.base,
                                f"rt.scatter({base}, {idx}, {value}, {mask or 'None'})", None)
        raise ValueError(f"not an l-value: {type(target).__name__}")

    def s_Call(self, s: ir.Call) -> None:
        callee = s.callee
        args = []
        for a, p in zip(s.args, callee.params, strict=True):
            if p.direction is not ir.ParamDir.OUT:
                args.append(self.expr(a))
        # A call whose inputs are all lane-invariant computes the same for every lane: run
        # it unmasked, so its results stay lane-invariant (one lane wide), and once per
        # evaluator call.  Not a call that may discard: the lanes it retires depend on the
        # mask, and discarding is an effect, not a result.
        ins = [a for a, p in zip(s.args, callee.params, strict=True)
               if p.direction is not ir.ParamDir.OUT]
        uniform = not self.mw.written_statics and id(callee) not in self.mw.discarding and \
            all(self.u.uniform(a) for a in ins)
        mask = "None" if uniform else self._mask_code()
        if self.bmode is not None:
            call = f"{self.mw.batched_callee(callee)}({self.bmode.g}, {mask}"
        else:
            call = f"{func_name(callee.name, callee.overload)}(g, {mask}"
        call += "".join(", " + a for a in args) + ")"
        has_value = callee.return_type.hlsl != "void"
        outs = [(a, p) for a, p in zip(s.args, callee.params, strict=True)
                if p.direction is not ir.ParamDir.IN]
        count = int(has_value) + len(outs)
        if uniform and count and self.fn is not None:
            call = self._memo_code(call, self._deps(ins))
        if count == 0:
            self.line(call)
            return
        if count == 1:
            results = [self.temp()]
            # a void function with one out parameter returns a 1-tuple
            self.line(f"{results[0]} = {call}" if has_value else f"{results[0]}, = {call}")
        else:
            results = [self.temp() for _ in range(count)]
            self.line(f"{', '.join(results)} = {call}")
        k = 0
        if has_value:
            if s.result is not None:
                if id(s.result) not in self.names:
                    self.name(s.result)
                self.assign(ir.Load(s.result), results[0])
            k = 1
        for (a, _p), r in zip(outs, results[k:], strict=True):
            self.assign(a, r)

    def s_If(self, s: ir.If) -> None:
        if self.u.uniform(s.cond):
            self._uniform_if(s)
        else:
            self._varying_if(s)

    def _materialize(self, m: str | None, m_in: str | None) -> str:
        if m is None:
            return "rt.ones(g)"
        if m is NONE_ACTIVE:
            return f"rt.none_like({m_in})" if m_in is not None else "rt.none_like(rt.ones(g))"
        return m

    def _uniform_if(self, s: ir.If) -> None:
        m_in = self.mask
        self.line(f"if rt.u({self.expr(s.cond)}):")
        self.indent += 1
        self.block(s.then)
        if len(self.lines) and self.lines[-1].endswith(":"):
            self.line("pass")
        self.indent -= 1
        then_out, then_end = self.mask, len(self.lines)
        else_out = m_in
        self.mask = m_in
        else_end = None
        if s.orelse is not None and s.orelse.stmts:
            self.line("else:")
            self.indent += 1
            self.block(s.orelse)
            if self.lines[-1].endswith(":"):
                self.line("pass")
            self.indent -= 1
            else_out, else_end = self.mask, len(self.lines)
        live = [o for o in (then_out, else_out) if o is not EXITED]
        if not live:
            self.mask = EXITED
            return
        if all(o == live[0] for o in live):
            self.mask = live[0]
            return
        mo = self.temp("m")
        pad = "    " * (self.indent + 1)
        if else_out is not EXITED:
            text = f"{pad}{mo} = {self._materialize(else_out, m_in)}"
            if else_end is None:
                self.lines.append("    " * self.indent + "else:")
                self.lines.append(text)
            else:
                self.lines.insert(else_end, text)
        if then_out is not EXITED:
            self.lines.insert(then_end, f"{pad}{mo} = {self._materialize(then_out, m_in)}")
        self.mask = mo

    def _varying_if(self, s: ir.If) -> None:
        m_in = self.mask
        c = self.temp("c")
        self.line(f"{c} = {self.expr(s.cond)}")
        mt = self.temp("m")
        self.line(f"{mt} = {c}" if m_in is None else f"{mt} = rt.and_({m_in}, {c})")
        saved_park = self.park_level
        self.park_level = self.depth
        self.div_depth += 1
        then_out = self._masked_branch(s.then, mt)
        me = None
        else_out = None
        if s.orelse is not None and s.orelse.stmts:
            me = self.temp("m")
            self.line(f"{me} = ~{c}" if m_in is None else f"{me} = rt.andnot({m_in}, {c})")
            else_out = self._masked_branch(s.orelse, me)
        self.div_depth -= 1
        self.park_level = saved_park
        if then_out == mt and (me is None or else_out == me):
            self.mask = m_in
            return
        terms = []
        if then_out is not NONE_ACTIVE:
            terms.append(then_out)
        if me is None:
            terms.append(f"~{c}" if m_in is None else f"rt.andnot({m_in}, {c})")
        elif else_out is not NONE_ACTIVE:
            terms.append(else_out)
        if not terms:
            self.mask = NONE_ACTIVE
            return
        if len(terms) == 1 and not terms[0].startswith(("~", "rt.")):
            self.mask = terms[0]
            return
        mo = self.temp("m")
        self.line(f"{mo} = {' | '.join(terms)}")
        self.mask = mo

    def _masked_branch(self, b: ir.Block, mask: str) -> str:
        self.line(f"if rt.some({mask}):")
        self.indent += 1
        self.mask = mask
        start = len(self.lines)
        self.block(b)
        if len(self.lines) == start:
            self.line("pass")
        self.indent -= 1
        out = self.mask
        if out not in (mask, NONE_ACTIVE):
            self.line("else:")
            self.line(f"    {out} = {mask}")
        return out

    def s_Loop(self, s: ir.Loop) -> None:
        if self.bmode is None and self.fn is not None and BATCH_LOOPS:
            plan = batch_plan(s, self.u, self.mw.batch_safe)
            if plan is not None:
                self._batched_loop(s, plan)
                return
        varying = self.u.loop_varying.get(id(s), True)
        m_in = self.mask
        has_exit = contains(s.body, (ir.Return, ir.Discard)) or \
            contains(s.cond_prelude, (ir.Return, ir.Discard))
        has_cont = contains(s.body, ir.Continue, own_loop_only=True)
        if has_exit:
            # Lanes may return in one iteration and must keep their out values in the next.
            self.retired = True
        if varying:
            lm = self.temp("lm")
            self.line(f"{lm} = rt.live(g, {self._mask_code()})")
            ctx = _LoopCtx(True, self.div_depth + 1, lm, step=s.step, loop=s)
            if has_exit:
                ctx.exit_var = self.temp("lx")
                self.line(f"{ctx.exit_var} = None")
            saved_park = self.park_level
            self.park_level = self.depth
            self.div_depth += 1
        else:
            lm = None
            if has_exit:
                lm = self.temp("lm")
                self.line(f"{lm} = {self._mask_code()}")
            ctx = _LoopCtx(False, self.div_depth, lm, step=s.step, loop=s)
        if has_cont and varying:
            ctx.cont_var = self.temp("ct")
        self.loops.append(ctx)
        it = self.temp("i")
        self.line(f"for {it} in rt.iterations():")
        self.indent += 1
        self.mask = lm if lm is not None else m_in
        if s.test_first:
            self._loop_test(s, ctx)
        if ctx.cont_var:
            self.line(f"{ctx.cont_var} = None")
        if self.mask not in (EXITED, NONE_ACTIVE):
            self.block(s.body)
        if self.mask is not EXITED:
            self._end_of_body(ctx)
            self.block(s.step)
            if not s.test_first and self.mask is not EXITED:
                self._loop_test(s, ctx)
        if self.lines[-1].endswith(":"):
            self.line("pass")
        self.indent -= 1
        self.line("else:")
        fname = func_name(self.fn.sig.name, self.fn.sig.overload)
        self.line(f"    rt.runaway({fname!r}, {self._loop_number(s)})")
        self.loops.pop()
        if varying:
            self.div_depth -= 1
            self.park_level = saved_park
        if ctx.exit_var:
            out = self.temp("m")
            self.line(f"{out} = rt.fin({ctx.exit_var}, rt.none_like({lm}))")
            self.mask = out
        elif lm is not None and not varying:
            self.mask = lm
        else:
            self.mask = m_in

    def _loop_number(self, s: ir.Loop) -> int:
        if self.loop_numbers is None:
            self.loop_numbers = {id(x): k for k, x in enumerate(function_loops(self.fn))}
        return self.loop_numbers[id(s)]

    def _loop_test(self, s: ir.Loop, ctx: _LoopCtx) -> None:
        self.block(s.cond_prelude)
        if s.cond is None or self.mask is EXITED:
            return
        cond = self.expr(s.cond)
        if not ctx.varying:
            self.line(f"if not rt.u({cond}):")
            self.line("    break")
            return
        c = self.temp("c")
        self.line(f"{c} = {cond}")
        lm = ctx.mask_var
        cur = self._mask_code()
        if ctx.exit_var:
            self.line(f"{ctx.exit_var} = rt.acc({ctx.exit_var}, rt.andnot({cur}, {c}))")
        self.line(f"{lm} = rt.and_({cur}, {c})")
        self.line(f"if not rt.some({lm}):")
        self.line("    break")
        self.mask = lm

    def _end_of_body(self, ctx: _LoopCtx) -> None:
        """Lanes that finished the body or continued go on to the step and next iteration."""
        lm = ctx.mask_var
        if lm is None:
            return
        bo = self.mask
        if ctx.cont_var:
            new = (f"rt.fin({ctx.cont_var}, rt.none_like({lm}))" if bo is NONE_ACTIVE
                   else f"rt.acc({ctx.cont_var}, {self._mask_code()})")
        elif bo is NONE_ACTIVE:
            new = f"rt.none_like({lm})"
        else:
            new = self._mask_code()
        if new != lm:
            self.line(f"{lm} = {new}")
            self.line(f"if not rt.some({lm}):")
            self.line("    break")
        self.mask = lm

    def s_Return(self, s: ir.Return) -> None:
        value = self.expr(s.value) if s.value is not None else None
        if self.div_depth == 0:
            # Every live lane returns here: leave the Python function.
            self.emit_exit(value)
            return
        if value is not None:
            self.uses_rv = True
            self.line(f"rv = rt.ret(rv, {self._mask_code()}, {value})")
        self._retire()

    def s_Discard(self, s: ir.Discard) -> None:
        self.line(f"g['#discard'] = rt.acc(g['#discard'], rt.live(g, {self._mask_code()}))")
        if self.div_depth == 0:
            self.emit_exit(None)
            return
        self._retire()

    def _retire(self) -> None:
        self.retired = True
        self.mask = NONE_ACTIVE

    def s_Break(self, s: ir.Break) -> None:
        ctx = self.loops[-1]
        if ctx.exit_var:
            self.line(f"{ctx.exit_var} = rt.acc({ctx.exit_var}, rt.live(g, {self._mask_code()}))")
        if self.div_depth == ctx.div_inside:
            if ctx.mask_var is not None and not ctx.varying and self.mask != ctx.mask_var:
                self.line(f"{ctx.mask_var} = {self._mask_code()}")
            self.line("break")
            self.mask = EXITED
            return
        self.mask = NONE_ACTIVE

    def s_Continue(self, s: ir.Continue) -> None:
        ctx = self.loops[-1]
        if ctx.varying:
            self.line(f"{ctx.cont_var} = rt.acc({ctx.cont_var}, {self._mask_code()})")
            self.mask = NONE_ACTIVE
            return
        # A lane-invariant continue: run the step here, then Python's continue.  A do/while
        # tests its condition after the step, and Python's continue would skip that test (a
        # loop that never ends, or a condition's side effect lost): test it here too.
        if ctx.mask_var is not None and self.mask != ctx.mask_var:
            self.line(f"{ctx.mask_var} = {self._mask_code()}")
        self.block(ctx.step)
        if self.mask is not EXITED and not ctx.loop.test_first:
            self._loop_test(ctx.loop, ctx)
        if self.mask is not EXITED:
            self.line("continue")
        self.mask = EXITED
