"""Parse actions: the postlexer that retypes identifiers, and the AST builder.

Stage: the part of parsing that runs per token and per reduction, on both parser paths
(hlslc/front/parser.py picks the path and owns the shared instances).  What it guarantees:

- `TypeNames` turns identifiers that name types into TYPE_NAME (builtin types, and struct or
  typedef names as soon as their declaration starts) and texture/sampler/buffer object names
  into RESOURCE_TYPE, and a reserved word into RESERVED.  With types known to the lexer,
  `(T)x` (cast) and `(x)` (parentheses) are different token sequences and the LALR(1)
  grammar needs no backtracking.  It also counts open brackets and raises `TooDeep` past
  NESTING_LIMIT.
- `Builder` has one method per rule or alias of grammar.lark; each builds its node at once,
  so no parse tree is built and nothing walks a tree recursively.  Every node gets
  `span` = origin.span(start, length) of the text it covers, and no node is nested deeper
  than NESTING_LIMIT (`TooDeep` otherwise), so later stages may recurse over the AST.
- Both keep their per-parse data in one `State`, set by the parser for each parse.
"""

from __future__ import annotations

import re

from hlslc.diagnostics import Diagnostics
from hlslc.front import ast
from hlslc.front.lexer import Token
from hlslc.front.stages import GS_PRIMITIVES, STAGE_TYPES
from hlslc.source import OriginMap, Span

NESTING_LIMIT = 256
_STRING_PART = re.compile(r'"([^"\n]*)"')  # the parts of a (possibly adjacent) string literal

# --- type names the lexer must know ----------------------------------------------------------

_SCALAR_BASES = (
    "bool", "int", "uint", "dword", "half", "float", "double",
    "min16float", "min10float", "min16int", "min12int", "min16uint",
    "int16_t", "uint16_t", "int32_t", "uint32_t", "int64_t", "uint64_t",
    "float16_t", "float32_t", "float64_t",
)  # fmt: skip


def _builtin_type_names() -> frozenset[str]:
    names = {"void", "vector", "matrix", "string"}
    for base in _SCALAR_BASES:
        names.add(base)
        for r in "1234":
            names.add(base + r)
            for c in "1234":
                names.add(f"{base}{r}x{c}")
    return frozenset(names)


BUILTIN_TYPES = _builtin_type_names()

# Object types the parser accepts so that using them can be reported as unsupported; the one
# list (the checker reads it too).
RESOURCE_TYPES = frozenset((
    "Texture1D", "Texture1DArray", "Texture2D", "Texture2DArray", "Texture2DMS",
    "Texture2DMSArray", "Texture3D", "TextureCube", "TextureCubeArray",
    "RWTexture1D", "RWTexture1DArray", "RWTexture2D", "RWTexture2DArray", "RWTexture3D",
    "SamplerState", "SamplerComparisonState", "sampler", "sampler1D", "sampler2D",
    "sampler3D", "samplerCUBE", "texture", "Buffer", "RWBuffer", "StructuredBuffer",
    "RWStructuredBuffer", "AppendStructuredBuffer", "ConsumeStructuredBuffer",
    "ByteAddressBuffer", "RWByteAddressBuffer", "ConstantBuffer", "TextureBuffer",
))  # fmt: skip

OPENERS = {"LPAR": ")", "LSQB": "]", "LBRACE": "}"}
_CLOSERS = frozenset(("RPAR", "RSQB", "RBRACE"))


# Words that are keywords wherever they appear.  The contextual lexer reads a keyword as an
# identifier where the keyword cannot stand, so an IDENT spelled like one is always an error
# (without this check `if (c) else;` would parse `else` as an expression).
RESERVED = frozenset((
    "if", "else", "for", "while", "do", "return", "break", "continue", "discard", "struct",
    "cbuffer", "tbuffer", "typedef", "true", "false", "switch", "case", "default", "goto",
))  # fmt: skip


class TooDeep(Exception):
    """Raised by the postlexer or the builder when the nesting limit is passed."""

    def __init__(self, start: int, length: int) -> None:
        super().__init__("nesting too deep")
        self.start = start
        self.length = length


class State:
    """Everything one parse needs besides the Lark tables (one per `parse` call)."""

    __slots__ = ("origin", "diags", "info", "user_types", "brackets", "bracket_after", "last",
                 "before", "stmt_first", "text", "literals")

    def __init__(self, text: str, origin: OriginMap, diags: Diagnostics) -> None:
        self.text = text
        self.origin = origin
        self.diags = diags
        # id(node) -> (start offset, end offset, AST depth), for the parents' spans and depth.
        self.info: dict[int, tuple[int, int, int]] = {}
        self.user_types: set[str] = set()
        self.brackets: list[Token] = []  # open brackets, innermost last
        self.bracket_after: list[str | None] = []  # type of the token before each bracket
        self.last: Token | None = None  # the last token handed to the parser
        self.before: Token | None = None  # the one before it
        self.stmt_first: Token | None = None  # first token of the current statement
        self.literals: dict[str, str] = {}  # string terminal -> its text (error wording)


_NAMES_A_BLOCK = ("CBUFFER", "TBUFFER")  # the next identifier is a name even if it is a type's


class TypeNames:
    """Retypes identifiers (see the module docstring) and enforces the bracket limit (the
    postlexer of both paths: Lark's `postlex=` and the table-driven lexer's consumer)."""

    always_accept = ("IDENT",)

    def __init__(self) -> None:
        self.state: State | None = None

    def process(self, stream):
        st = self.state
        assert st is not None
        user_types = st.user_types
        brackets = st.brackets
        bracket_after = st.bracket_after
        prev = prev2 = None
        typedef_depth = -1  # bracket depth of a `typedef` whose name is still to come
        decl_parens: list[bool] = []  # per open bracket: a function declaration's parameters
        for tok in stream:
            t = tok.type
            if t == "IDENT":
                v = tok.value
                if prev == "STRUCT":
                    user_types.add(v)  # known from here on: `struct S` ... `S s;`
                elif prev == "DOT" or prev in _NAMES_A_BLOCK:
                    pass  # a member or swizzle, or `cbuffer ConstantBuffer`: never a type
                elif v in BUILTIN_TYPES or v in user_types or v in STAGE_TYPES:
                    tok.type = "TYPE_NAME"
                elif v in GS_PRIMITIVES and prev in ("LPAR", "COMMA") and decl_parens \
                        and decl_parens[-1]:
                    tok.type = "PRIMITIVE"  # `void GS(point V v[1], ...)` (front.stages)
                elif v in RESOURCE_TYPES:
                    tok.type = "RESOURCE_TYPE"
                elif v in RESERVED:
                    tok.type = "RESERVED"  # no rule takes it: the parser reports it in context
                elif typedef_depth == len(brackets):
                    user_types.add(v)
                    typedef_depth = -1
            elif t in OPENERS:
                brackets.append(tok)
                bracket_after.append(prev)
                # a function declaration's parameter list: `TYPE NAME (`
                decl_parens.append(t == "LPAR" and prev == "IDENT"
                                   and prev2 in ("TYPE_NAME", "RESOURCE_TYPE"))
                if len(brackets) > NESTING_LIMIT:
                    raise TooDeep(tok.start_pos, 1)
            elif t in _CLOSERS:
                if brackets:
                    brackets.pop()
                    bracket_after.pop()
                if decl_parens:
                    decl_parens.pop()
            elif t == "TYPEDEF":
                typedef_depth = len(brackets)
            if prev is None or prev in ("SEMI", "LBRACE", "RBRACE") or (
                    prev == "LPAR" and prev2 == "FOR"):
                st.stmt_first = tok
            st.before = st.last
            st.last = tok
            prev2 = prev
            prev = tok.type
            yield tok


class _Part:
    """An intermediate value that is not an AST node (a declarator's `[dim]` or semantic)."""

    __slots__ = ("kind", "value", "start", "end")

    def __init__(self, kind: str, value, start: int, end: int) -> None:
        self.kind = kind
        self.value = value
        self.start = start
        self.end = end


_Node = ast.Node

# Binding strength of the binary operators (C's; higher binds tighter).
_BINARY_PRECEDENCE = {
    "||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6,
    "<": 7, ">": 7, "<=": 7, ">=": 7, "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10,
}  # fmt: skip


class Builder:
    """The reductions: one method per rule or alias of grammar.lark, each building a node
    (called by lalr.Parser, or by Lark as its `transformer=`)."""

    def __init__(self) -> None:
        self.state: State | None = None

    # -- helpers --

    def _start(self, x) -> int:
        if type(x) is Token:
            return x.start_pos
        if isinstance(x, _Node):
            return self.state.info[id(x)][0]
        if isinstance(x, _Part):
            return x.start
        return self._start(x[0])  # a non-empty list from params/args/modifiers/attributes

    def _end(self, x) -> int:
        if type(x) is Token:
            return x.end_pos
        if isinstance(x, _Node):
            return self.state.info[id(x)][1]
        if isinstance(x, _Part):
            return x.end
        return self._end(x[-1])

    def _mk(self, cls, first, last, *fields):
        """Build `cls(*fields)` spanning from `first` to `last` (tokens, nodes or parts)."""
        st = self.state
        info = st.info
        depth = 0
        for f in fields:
            if isinstance(f, _Node):
                d = info[id(f)][2]
                if d > depth:
                    depth = d
            elif type(f) is tuple:
                for x in f:
                    if isinstance(x, _Node):
                        d = info[id(x)][2]
                        if d > depth:
                            depth = d
        # Tokens are the common case: test for them inline (this runs once per node).
        start = first.start_pos if type(first) is Token else self._start(first)
        end = last.end_pos if type(last) is Token else self._end(last)
        if depth >= NESTING_LIMIT:
            raise TooDeep(start, 1)
        node = cls(*fields, span=st.origin.span(start, end - start))
        info[id(node)] = (start, end, depth + 1)
        return node

    def _leaf(self, cls, tok: Token, *fields):
        """`_mk` for a node of one token whose fields are plain values (names, literals)."""
        st = self.state
        start = tok.start_pos
        end = tok.end_pos
        node = cls(*fields, span=st.origin.span(start, end - start))
        st.info[id(node)] = (start, end, 1)
        return node

    # -- translation unit and declarations --

    def start(self, children):
        decls = []
        for d in children:
            if d is None:
                continue
            if type(d) is ast.VarDecl and d.type.name in RESOURCE_TYPES:
                d = ast.ResourceDecl(d.type.name, d.type.args, d.declarators, span=d.span)
            decls.append(d)
        st = self.state
        span = st.origin.span(0, len(st.text)) if st.text else None
        return ast.TranslationUnit(tuple(decls), span=span)

    def top_decl(self, children):
        return None  # a stray ';' at file scope

    def pragma(self, children):
        tok = children[0]
        m = re.match(r"#[ \t]*pragma[ \t]*([A-Za-z_]\w*)?[ \t]*(.*)$", tok.value)
        name = (m.group(1) or "") if m else ""
        rest = m.group(2).strip() if m else ""
        if rest.startswith("(") and rest.endswith(")"):
            args = tuple(a.strip() for a in rest[1:-1].split(",") if a.strip())
        else:
            args = tuple(rest.split())
        return self._mk(ast.Pragma, tok, tok, name, args)

    def struct_decl(self, children):
        mods, kw, name, *parts, semi = children
        fields = tuple(p for p in parts if type(p) is ast.VarDecl)
        methods = tuple(p for p in parts if type(p) is ast.FunctionDecl)
        decls = tuple(p for p in parts if type(p) is ast.Declarator)
        return self._mk(ast.StructDecl, mods or kw, semi, name.value if name is not None else "",
                        fields, methods, decls, tuple(m.value for m in mods) if mods else ())

    def cbuffer_decl(self, children):
        kw, name, reg, *members, rbrace = children
        register = reg.value[0] if reg is not None else None
        return self._mk(ast.CBufferDecl, kw, rbrace, name.value, register, tuple(members),
                        kw.value)

    def typedef_decl(self, children):
        kw, _mods, typ, name, *dims, semi = children
        return self._mk(ast.Typedef, kw, semi, typ, name.value, tuple(p.value for p in dims))

    def var_decl(self, children):
        mods, typ, *decls, semi = children
        modifiers = tuple(m.value for m in mods) if mods else ()
        return self._mk(ast.VarDecl, mods or typ, semi, modifiers, typ, tuple(decls))

    def declarator(self, children):
        name, *parts, init = children
        dims = []
        semantic = packoffset = register = space = None
        state = ()
        for p in parts:
            if p.kind == "state":
                state = p.value
            elif p.kind == "dim":
                dims.append(p.value)
            elif p.kind == "semantic":
                semantic = p.value
            elif p.kind == "packoffset":
                packoffset = p.value
            else:
                register, space = p.value
        last = init if init is not None else (parts[-1] if parts else name)
        return self._mk(ast.Declarator, name, last, name.value, tuple(dims), semantic,
                        packoffset, register, init, space, state)

    def state_block(self, children):
        lbrace, *items, rbrace = children
        return _Part("state", tuple(items), lbrace.start_pos, rbrace.end_pos)

    def state_assign(self, children):
        name, value, _semi = children
        return (name.value, value)

    def dim(self, children):
        lsqb, expr, rsqb = children
        return _Part("dim", expr, lsqb.start_pos, rsqb.end_pos)

    def sem_name(self, children):
        tok = children[0]
        return _Part("semantic", tok.value, tok.start_pos, tok.end_pos)

    def register_part(self, children):
        reg, space, rpar = children
        return _Part("register", (reg.value, space.value if space else None),
                     reg.start_pos, rpar.end_pos)

    def sem_packoffset(self, children):
        reg, comp, rpar = children
        return _Part("packoffset", (reg.value, comp.value if comp else None),
                     reg.start_pos, rpar.end_pos)

    def init_list(self, children):
        lbrace, *items, rbrace = children
        return self._mk(ast.InitList, lbrace, rbrace, tuple(i for i in items if i is not None))

    def function_decl(self, children):
        attrs, mods, ret, name, params, semantic, body = children
        first = attrs or mods or ret
        return self._mk(
            ast.FunctionDecl, first, body,
            tuple(attrs) if attrs else (),
            tuple(m.value for m in mods) if mods else (),
            ret, name.value,
            tuple(params) if params else (),
            semantic.value if semantic is not None else None,
            body if isinstance(body, ast.Block) else None,
        )

    def params(self, children):
        if len(children) == 1:
            p = children[0]
            if p.type.name == "void" and not p.type.args and not p.name and not p.modifiers \
                    and not p.dims and p.semantic is None and p.default is None:
                return []  # `f(void)`: no parameters
        return children

    def param(self, children):
        mods, typ, name, *dims, semantic, default = children
        last = default or semantic or (dims[-1] if dims else name or typ)
        return self._mk(
            ast.Param, mods or typ, last,
            tuple(m.value for m in mods) if mods else (),
            typ, name.value if name is not None else "", tuple(d.value for d in dims),
            semantic.value if semantic is not None else None,
            default,
        )

    def modifiers(self, children):
        return children

    def attributes(self, children):
        return children

    def attribute(self, children):
        lsqb, name, *args, rsqb = children
        values = []
        for a in args:
            if a is None:
                continue
            if isinstance(a, (ast.IntLit, ast.FloatLit)):
                values.append(a.value)
            elif isinstance(a, ast.Name):
                values.append(a.name)  # a name: the checker resolves constants
            elif isinstance(a, _Node):
                values.append(a)  # a constant expression, folded by the checker
            elif a.value.startswith('"'):  # a string literal, with its quotes; adjacent
                values.append('"' + "".join(_STRING_PART.findall(a.value)) + '"')  # joined
            else:
                values.append(a.value)  # a type name
        return self._mk(ast.Attribute, lsqb, rsqb, name.value, tuple(values))

    def type(self, children):
        name = children[0]
        args = []
        for a in children[1:-1] if len(children) > 1 else ():
            if a is None:
                continue
            args.append(self._int_value(a)[0] if type(a) is Token else a)
        if not args and (len(children) == 1 or children[-1] is None):  # a plain `float3`
            return self._leaf(ast.TypeRef, name, name.value, ())
        last = children[-1] if children[-1] is not None else name
        return self._mk(ast.TypeRef, name, last, name.value, tuple(args))

    def unsigned_type(self, children):
        """`unsigned int` is `uint` (and `unsigned int3` is `uint3`), as in FXC and DXC."""
        unsigned, name = children
        v = name.value
        mapped = "u" + v if v.startswith("int") else f"unsigned {v}"
        return self._mk(ast.TypeRef, unsigned, name, mapped, ())

    # -- statements --

    def block(self, children):
        lbrace, *stmts, rbrace = children
        return self._mk(ast.Block, lbrace, rbrace, tuple(stmts))

    def if_stmt(self, children):
        attrs, kw, cond, then, *rest = children
        orelse = rest[1] if rest else None
        return self._mk(ast.If, attrs or kw, orelse or then, cond, then, orelse,
                        tuple(attrs) if attrs else ())

    def while_stmt(self, children):
        attrs, kw, cond, body = children
        return self._mk(ast.While, attrs or kw, body, cond, body, tuple(attrs) if attrs else ())

    def for_stmt(self, children):
        attrs, kw, init, cond, step, body = children
        return self._mk(ast.For, attrs or kw, body, init, cond, step, body,
                        tuple(attrs) if attrs else ())

    def do_while(self, children):
        attrs, kw, body, _while, cond, semi = children
        return self._mk(ast.DoWhile, attrs or kw, semi, body, cond,
                        tuple(attrs) if attrs else ())

    def switch_stmt(self, children):
        attrs, kw, selector, *items, rbrace = children
        cases: list[ast.SwitchCase] = []
        labels: list = []  # pending labels (parts) of the group being read
        body: list[ast.Stmt] = []
        first = last = None

        def close():
            if labels:
                cases.append(self._mk(ast.SwitchCase, first, last or labels[-1],
                                      tuple(p.value for p in labels), tuple(body)))

        for item in items:
            if isinstance(item, _Part):
                if body:
                    close()
                    labels.clear()
                    body.clear()
                    last = None
                if not labels:
                    first = item
                labels.append(item)
            elif not labels:
                st = self.state
                raise st.diags.fatal("statement in a switch before its first 'case' label",
                                     item.span)
            else:
                body.append(item)
                last = item
        close()
        return self._mk(ast.Switch, attrs or kw, rbrace, selector, tuple(cases),
                        tuple(attrs) if attrs else ())

    def case_label(self, children):
        kw, value = children
        return _Part("case", value, kw.start_pos, self._end(value))

    def default_label(self, children):
        kw = children[0]
        return _Part("default", None, kw.start_pos, kw.end_pos)

    def decl_stmt(self, children):
        decl = children[0]
        return self._mk(ast.DeclStmt, decl, decl, decl)

    def expr_stmt(self, children):
        expr, semi = children
        return self._mk(ast.ExprStmt, expr, semi, expr)

    def no_init(self, children):
        return None

    def empty_stmt(self, children):
        return self._mk(ast.EmptyStmt, children[0], children[0])

    def return_stmt(self, children):
        kw, value, semi = children
        return self._mk(ast.Return, kw, semi, value)

    def break_stmt(self, children):
        return self._mk(ast.Break, children[0], children[1])

    def continue_stmt(self, children):
        return self._mk(ast.Continue, children[0], children[1])

    def discard_stmt(self, children):
        return self._mk(ast.Discard, children[0], children[1])

    # -- expressions --

    def comma(self, children):
        return self._mk(ast.Comma, children[0], children[-1], tuple(children))

    def assign(self, children):
        target, op, value = children
        return self._mk(ast.Assign, target, value, op.value, target, value)

    def conditional(self, children):
        cond, true, false = children
        return self._mk(ast.Conditional, cond, false, cond, true, false)

    def binary(self, children):
        """`x0 op1 x1 op2 x2 ...` -> left-associative Binary nodes by C precedence
        (operator-precedence parsing with explicit stacks: no recursion)."""
        mk = self._mk
        operands = [children[0]]
        ops: list[str] = []
        for i in range(1, len(children), 2):
            op = children[i].value
            prec = _BINARY_PRECEDENCE[op]
            while ops and _BINARY_PRECEDENCE[ops[-1]] >= prec:
                rhs = operands.pop()
                lhs = operands.pop()
                operands.append(mk(ast.Binary, lhs, rhs, ops.pop(), lhs, rhs))
            ops.append(op)
            operands.append(children[i + 1])
        while ops:
            rhs = operands.pop()
            lhs = operands.pop()
            operands.append(mk(ast.Binary, lhs, rhs, ops.pop(), lhs, rhs))
        return operands[0]

    def cast(self, children):
        lpar, typ, *dims, operand = children
        for d in dims:
            if d.value is None:
                raise self.state.diags.fatal(
                    "array size required in a cast", self.state.origin.span(d.start, 2))
        return self._mk(ast.Cast, lpar, operand, typ, tuple(d.value for d in dims), operand)

    def unary(self, children):
        op, operand = children
        return self._mk(ast.Unary, op, operand, op.value, operand)

    def postfix(self, children):
        operand, op = children
        return self._mk(ast.Postfix, operand, op, op.value, operand)

    def index(self, children):
        base, index, rsqb = children
        return self._mk(ast.Index, base, rsqb, base, index)

    def member(self, children):
        base, name = children
        return self._mk(ast.Member, base, name, base, name.value)

    def method_call(self, children):
        base, name, args, rpar = children
        return self._mk(ast.MethodCall, base, rpar, base, name.value, tuple(args or ()))

    def call(self, children):
        callee, args, rpar = children
        if type(callee) is Token:
            name = callee.value
        elif not callee.args:
            name = callee.name  # `float4(...)`: a plain name, like a function call
        else:
            name = callee  # `vector<float, 3>(...)` keeps its TypeRef
        return self._mk(ast.Call, callee, rpar, name, tuple(args or ()))

    def args(self, children):
        return children

    def paren(self, children):
        lpar, expr, rpar = children
        # No node for parentheses; the parent's span still starts at '(' and ends at ')'.
        info = self.state.info
        _, _, depth = info[id(expr)]
        info[id(expr)] = (lpar.start_pos, rpar.end_pos, depth)
        return expr

    def name(self, children):
        tok = children[0]
        return self._leaf(ast.Name, tok, tok.value)

    def int_lit(self, children):
        tok = children[0]
        value, suffix = self._int_value(tok)
        return self._leaf(ast.IntLit, tok, value, suffix, tok.value)

    def float_lit(self, children):
        tok = children[0]
        value, suffix = self._float_value(tok)
        return self._leaf(ast.FloatLit, tok, value, suffix, tok.value)

    def bool_lit(self, children):
        tok = children[0]
        return self._leaf(ast.BoolLit, tok, tok.value == "true")

    # -- literal values --

    def _int_value(self, tok: Token) -> tuple[int, str]:
        text = tok.value
        body = text.rstrip("uUlL")
        tail = text[len(body):].lower()
        suffix = ("u" if "u" in tail else "") + ("l" if "l" in tail else "")
        if body[:2] in ("0x", "0X"):
            return int(body[2:], 16), suffix
        if len(body) > 1 and body[0] == "0":
            bad = next((c for c in body if c in "89"), None)
            if bad is not None:
                st = self.state
                st.diags.error(f"invalid digit '{bad}' in octal constant",
                               st.origin.span(tok.start_pos, len(text)))
                return 0, suffix
            return int(body, 8), suffix
        return int(body), suffix

    @staticmethod
    def _float_value(tok: Token) -> tuple[float, str]:
        text = tok.value
        suffix = ""
        if text[-1] in "fFhHlL":
            suffix = text[-1].lower()
            text = text[:-1]
        return float(text), suffix  # overflow gives inf; the lowerer warns


def span_at(state: State, offset: int, length: int = 1) -> Span | None:
    """The span at `offset` of the parsed text (None where the origin map has none)."""
    try:
        return state.origin.span(max(0, offset), max(1, length))
    except LookupError:
        return None
