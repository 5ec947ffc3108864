"""Parse: preprocessed HLSL text -> `ast.TranslationUnit`.

Stage contract (see hlslc/compiler.py): `parse(text, origin, diags)` returns the AST of the
whole text or raises `CompileError` after reporting exactly one error (an LALR parser cannot
recover well, so the first syntax error ends the parse).  Nothing else escapes: lexer and
parser failures, nesting limits and bad literals all become diagnostics with a span.

How it works:
- grammar.lark is the one definition of the syntax.  `python -m hlslc.front.gen_tables` runs
  Lark's analysis of it at development time and writes _tables.py (plain literals: the
  terminals, the LALR table, how each rule's children reach the builder); lexer.py and
  lalr.py run those tables the way Lark's contextual lexer and LALR parser would.  A process
  pays about 3 ms to set that up and never imports Lark.  When grammar.lark no longer matches
  the tables' hash (edited, not regenerated), or with HLSLC_PARSER=lark, Lark itself runs the
  grammar instead (its analysis cached on disk in the user cache dir); both paths give the
  same trees and the same diagnostics (tests/test_parser_tables.py).
- A postlexer turns identifiers that name types into TYPE_NAME (builtin types, and struct or
  typedef names as soon as their declaration starts) and texture/sampler/buffer object names
  into RESOURCE_TYPE.  With types known to the lexer, `(T)x` (cast) and `(x)` (parentheses)
  are different token sequences and the LALR(1) grammar needs no backtracking.
- Each reduction calls its `_Builder` method at once (lalr.Parser, or Lark with the builder
  as `transformer=`): no parse tree is built and nothing walks a tree recursively.

Invariants of the result:
- Every node has `span` = origin.span(start, length) of the text it covers.
- No node is nested deeper than NESTING_LIMIT (AST depth), and no bracket nests deeper than
  NESTING_LIMIT, so later stages may recurse over the AST without hitting Python's recursion
  limit (a few frames per level stay well under the default 1000).
"""

from __future__ import annotations

import _thread  # not `threading`: its import costs a millisecond of every process
import os
import re
import sys

from hlslc.diagnostics import CompileError, Diagnostics, Label
from hlslc.front import ast
from hlslc.front.lexer import Token, UnexpectedCharacters, UnexpectedInput, UnexpectedToken
from hlslc.source import OriginMap, Span

NESTING_LIMIT = 256

GRAMMAR_PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), "grammar.lark")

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

RESOURCE_TYPES = frozenset((
    "Texture1D", "Texture1DArray", "Texture2D", "Texture2DArray", "Texture2DMS",
    "Texture2DMSArray", "Texture3D", "TextureCube", "TextureCubeArray",
    "RWTexture1D", "RWTexture1DArray", "RWTexture2D", "RWTexture2DArray", "RWTexture3D",
    "SamplerState", "SamplerComparisonState", "sampler", "sampler1D", "sampler2D",
    "sampler3D", "samplerCUBE", "texture", "Buffer", "RWBuffer", "StructuredBuffer",
    "RWStructuredBuffer", "AppendStructuredBuffer", "ConsumeStructuredBuffer",
    "ByteAddressBuffer", "RWByteAddressBuffer", "ConstantBuffer", "TextureBuffer",
))  # fmt: skip

_OPENERS = {"LPAR": ")", "LSQB": "]", "LBRACE": "}"}
_CLOSERS = frozenset(("RPAR", "RSQB", "RBRACE"))

# Keywords that start a declaration (used to word "expected ';' after declaration").
_DECL_STARTERS = frozenset((
    "TYPE_NAME", "RESOURCE_TYPE", "STATIC", "CONST", "UNIFORM", "EXTERN", "VOLATILE",
    "ROW_MAJOR", "COLUMN_MAJOR", "PRECISE", "GROUPSHARED", "SHARED", "INLINE",
    "NOINTERPOLATION", "LINEAR", "CENTROID", "NOPERSPECTIVE", "SAMPLE", "SNORM", "UNORM",
    "TYPEDEF",
))  # fmt: skip


# Words that are keywords wherever they appear.  The contextual lexer reads a keyword as an
# identifier where the keyword cannot stand, so an IDENT spelled like one is always an error
# (without this check `if (c) else;` would parse `else` as an expression).
_RESERVED = frozenset((
    "if", "else", "for", "while", "do", "return", "break", "continue", "discard", "struct",
    "cbuffer", "tbuffer", "typedef", "true", "false", "switch", "case", "default", "goto",
))  # fmt: skip
_UNSUPPORTED = frozenset(("switch", "case", "default", "goto"))


class _TooDeep(Exception):
    """Raised by the postlexer or the builder when the nesting limit is passed."""

    def __init__(self, start: int, length: int) -> None:
        super().__init__("nesting too deep")
        self.start = start
        self.length = length


class _State:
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


class _TypeNames:
    """Retypes identifiers (see the module docstring) and enforces the bracket limit (the
    postlexer of both paths: Lark's `postlex=` and the table-driven lexer's consumer)."""

    always_accept = ("IDENT",)

    def __init__(self) -> None:
        self.state: _State | None = None

    def process(self, stream):
        st = self.state
        assert st is not None
        user_types = st.user_types
        brackets = st.brackets
        bracket_after = st.bracket_after
        prev = prev2 = None
        typedef_depth = -1  # bracket depth of a `typedef` whose name is still to come
        for tok in stream:
            t = tok.type
            if t == "IDENT":
                v = tok.value
                if prev == "STRUCT":
                    user_types.add(v)  # known from here on: `struct S` ... `S s;`
                elif prev == "DOT":
                    pass  # a member or swizzle, never a type
                elif v in BUILTIN_TYPES or v in user_types:
                    tok.type = "TYPE_NAME"
                elif v in RESOURCE_TYPES:
                    tok.type = "RESOURCE_TYPE"
                elif v in _RESERVED:
                    tok.type = "RESERVED"  # no rule takes it: the parser reports it in context
                elif typedef_depth == len(brackets):
                    user_types.add(v)
                    typedef_depth = -1
            elif t in _OPENERS:
                brackets.append(tok)
                bracket_after.append(prev)
                if len(brackets) > NESTING_LIMIT:
                    raise _TooDeep(tok.start_pos, 1)
            elif t in _CLOSERS:
                if brackets:
                    brackets.pop()
                    bracket_after.pop()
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


class _Builder:
    """The reductions: one method per rule or alias of grammar.lark, each building a node
    (called by lalr.Parser, or by Lark as its `transformer=`)."""

    def __init__(self) -> None:
        self.state: _State | None = None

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
            raise _TooDeep(start, 1)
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
        kw, name, *fields, semi = children
        return self._mk(ast.StructDecl, kw, semi, name.value, tuple(fields))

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
        semantic = packoffset = register = None
        for p in parts:
            if p.kind == "dim":
                dims.append(p.value)
            elif p.kind == "semantic":
                semantic = p.value
            elif p.kind == "packoffset":
                packoffset = p.value
            else:
                register = p.value[0]
        last = init if init is not None else (parts[-1] if parts else name)
        return self._mk(ast.Declarator, name, last, name.value, tuple(dims), semantic,
                        packoffset, register, init)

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
        return children

    def param(self, children):
        mods, typ, name, *dims, semantic, default = children
        last = default or semantic or (dims[-1] if dims else name)
        return self._mk(
            ast.Param, mods or typ, last,
            tuple(m.value for m in mods) if mods else (),
            typ, name.value, tuple(d.value for d in dims),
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
            if a.type == "INT":
                values.append(self._int_value(a)[0])
            elif a.type == "FLOAT":
                values.append(self._float_value(a)[0])
            else:
                values.append(a.value)  # identifier, or a string literal with its quotes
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


# --- the two ways to run the grammar ------------------------------------------------------------
#
# The table path (the default): _tables.py, generated from grammar.lark by gen_tables, is run
# by lexer.Lexer and lalr.Parser; a process pays ~3 ms to set it up and never imports Lark.
# The Lark path: Lark compiles grammar.lark itself (tens of ms even with its disk cache).  It
# is used when the tables are stale (grammar.lark edited since they were generated: the
# tables' hash differs) or when HLSLC_PARSER=lark; tests run both and compare.

_POSTLEX = _TypeNames()
_BUILDER = _Builder()
_LOCK = _thread.allocate_lock()  # the postlexer and builder keep per-parse state
_LARK = None  # the process's Lark object (Lark path), built on first use


class _Tables:
    """The table path's lexer and parser (built once per process)."""

    def __init__(self, tables) -> None:
        from hlslc.front.lalr import Parser
        from hlslc.front.lexer import Lexer

        self.parser = Parser(tables, _BUILDER)
        self.lexer = Lexer(tables, self.parser.rows)
        self.literals = tables.LITERALS


_TABLES: _Tables | None = None  # built on first use
_TABLES_FRESH: bool | None = None  # whether _tables.py matches grammar.lark (None: unchecked)


def _sha256_hex(data: bytes) -> str:
    # CPython's own SHA-256 module: hashlib would load OpenSSL (~4 ms of start-up).
    try:
        if sys.version_info >= (3, 12):
            from _sha2 import sha256
        else:
            from _sha256 import sha256
    except ImportError:
        from hashlib import sha256
    return sha256(data).hexdigest()


def _table_path() -> _Tables:
    global _TABLES
    if _TABLES is None:
        from hlslc.front import _tables

        with _LOCK:
            if _TABLES is None:
                _TABLES = _Tables(_tables)
    return _TABLES


def _fresh_tables() -> _Tables | None:
    """The table path, or None when _tables.py does not match grammar.lark (silently: the
    Lark path then gives the same results, only slower)."""
    global _TABLES_FRESH
    if _TABLES_FRESH is None:
        try:
            from hlslc.front import _tables
        except ImportError:
            _TABLES_FRESH = False
        else:
            try:
                with open(GRAMMAR_PATH, "rb") as f:
                    digest = _sha256_hex(f.read())
            except OSError:
                digest = None  # no grammar to compare with: trust the tables
            _TABLES_FRESH = digest in (None, _tables.GRAMMAR_SHA256)
    return _table_path() if _TABLES_FRESH else None


class _LarkPostLex:
    """The postlexer as Lark sees it: Lark's tokens become ours, then `_TypeNames` runs, so
    the builder and the error wording see the same tokens on both paths."""

    always_accept = _TypeNames.always_accept

    def process(self, stream):
        return _POSTLEX.process(
            Token(t.type, t.value, t.start_pos, t.end_pos) for t in stream)


_LARK_OPTIONS = dict(parser="lalr", lexer="contextual", maybe_placeholders=True,
                     propagate_positions=False)


def _cache_dir() -> str:
    env = os.environ.get("HLSLC_CACHE_DIR")
    if env:
        return env
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "hlslc")


def _cache_path(grammar: str) -> str:
    import lark

    key = "\0".join((grammar, lark.__version__, sys.version.split()[0], repr(_LARK_OPTIONS)))
    digest = _sha256_hex(key.encode("utf-8"))[:20]
    return os.path.join(_cache_dir(), f"grammar-{digest}.lark")


def build_lark(use_cache: bool = True, **extra):
    """Compile grammar.lark with Lark, our postlexer and builder attached (the Lark path;
    gen_tables and the tests use it too).  With `use_cache`, Lark keeps the analysed tables
    in the user cache dir (keyed by a hash of the grammar, the options and the Lark version;
    a stale or torn file is rebuilt).  `extra` options (tests pass debug=True) turn the cache
    off."""
    from lark import Lark

    with open(GRAMMAR_PATH, encoding="utf-8") as f:
        grammar = f.read()
    cache: str | bool = False
    if use_cache and not extra:
        path = _cache_path(grammar)
        try:
            os.makedirs(os.path.dirname(path), exist_ok=True)
            cache = path
        except OSError:
            pass  # no writable cache dir: every process analyses the grammar (slower start)
    return Lark(grammar, transformer=_BUILDER, postlex=_LarkPostLex(), cache=cache,
                **_LARK_OPTIONS, **extra)


def _get_lark():
    global _LARK
    if _LARK is None:
        _LARK = build_lark()
    return _LARK


# --- the stage entry point ---------------------------------------------------------------------


def parse(text: str, origin: OriginMap, diags: Diagnostics) -> ast.TranslationUnit:
    """Parse preprocessed `text`; spans come from `origin`.  Raises CompileError on error."""
    tables = _fresh_tables() if os.environ.get("HLSLC_PARSER") != "lark" else None
    if tables is None:
        return parse_with(_get_lark(), text, origin, diags)
    return _run(text, origin, diags, tables, None)


def parse_with(parser, text: str, origin: OriginMap,
               diags: Diagnostics) -> ast.TranslationUnit:
    """`parse` on the Lark path with a given Lark object from `build_lark` (tests use it on
    fresh builds)."""
    return _run(text, origin, diags, None, parser)


def parse_tables(text: str, origin: OriginMap,
                 diags: Diagnostics) -> ast.TranslationUnit:
    """`parse` on the table path, even if the tables are stale (tests compare the paths)."""
    return _run(text, origin, diags, _table_path(), None)


def _run(text: str, origin: OriginMap, diags: Diagnostics, tables: _Tables | None,
         lark_parser) -> ast.TranslationUnit:
    state = _State(text, origin, diags)
    with _LOCK:  # the postlexer and builder are shared by every parse
        _POSTLEX.state = state
        _BUILDER.state = state
        try:
            if tables is not None:
                state.literals = tables.literals
                stack: list[int] = []
                tokens = _POSTLEX.process(tables.lexer.lex(text, stack))
                tree = tables.parser.parse(tokens, stack)
            else:
                state.literals = _lark_literals(lark_parser)
                tree = _lark_parse(lark_parser, text)
        except _TooDeep as exc:
            raise diags.fatal(f"nesting too deep (limit {NESTING_LIMIT})",
                              _span_at(state, exc.start, exc.length)) from None
        except UnexpectedInput as exc:
            raise _syntax_error(state, exc) from None
        except RecursionError:  # defensive: nothing here should recurse, but never crash
            raise diags.fatal(f"nesting too deep (limit {NESTING_LIMIT})",
                              _span_at(state, 0, 1)) from None
        finally:
            _POSTLEX.state = None
            _BUILDER.state = None
    diags.check()
    return tree


def _lark_parse(lark_parser, text: str):
    """Lark's parse, with its syntax errors turned into ours (same fields either path)."""
    from lark import exceptions

    try:
        return lark_parser.parse(text)
    except exceptions.UnexpectedCharacters as exc:
        raise UnexpectedCharacters(exc.pos_in_stream) from None
    except exceptions.UnexpectedToken as exc:
        raise UnexpectedToken(exc.token, frozenset(exc.expected or ())) from None


def _lark_literals(lark_parser) -> dict[str, str]:
    """The text of each string terminal, as this Lark object compiled them (kept on it)."""
    literals = getattr(lark_parser, "_hlslc_literals", None)
    if literals is None:
        literals = {t.name: t.pattern.value for t in lark_parser.terminals
                    if t.pattern.type == "str"}
        lark_parser._hlslc_literals = literals
    return literals


def _span_at(state: _State, offset: int, length: int = 1) -> Span | None:
    try:
        return state.origin.span(max(0, offset), max(1, length))
    except LookupError:
        return None


# --- friendly syntax errors ------------------------------------------------------------------

_SPELLING = {
    "SEMI": "';'", "LPAR": "'('", "RPAR": "')'", "LBRACE": "'{'", "RBRACE": "'}'",
    "LSQB": "'['", "RSQB": "']'", "COMMA": "','", "COLON": "':'", "DOT": "'.'",
    "QMARK": "'?'", "IDENT": "identifier", "TYPE_NAME": "type name",
    "RESOURCE_TYPE": "type name", "INT": "integer literal", "FLOAT": "floating literal",
    "STRING": "string literal", "PRAGMA": "'#pragma'", "$END": "end of file",
    "ASSIGN": "'='", "GREATERTHAN": "'>'", "LESSTHAN": "'<'",
}
_EXPR_START = frozenset(("INT", "FLOAT", "LPAR"))
_STMT_BOUNDARY = frozenset(("RPAR", "SEMI", "LBRACE", "RBRACE", "ELSE", "DO"))


def _spell(term: str, literals: dict[str, str]) -> str:
    if term in _SPELLING:
        return _SPELLING[term]
    text = literals.get(term)  # a string terminal's text
    return f"'{text}'" if text else ""


def _describe(tok: Token) -> str:
    t = tok.type
    if t == "$END":
        return "end of file"
    if t == "RESERVED" or (t == "IDENT" and tok.value in _RESERVED):
        return f"keyword '{tok.value}'"
    if t == "IDENT":
        if tok.value in BUILTIN_TYPES or tok.value in RESOURCE_TYPES:
            return f"type name '{tok.value}'"
        return f"identifier '{tok.value}'"
    if t in ("TYPE_NAME", "RESOURCE_TYPE"):
        return f"type name '{tok.value}'"
    if t == "INT":
        return f"integer literal '{tok.value}'"
    if t == "FLOAT":
        return f"floating literal '{tok.value}'"
    if t == "PRAGMA":
        return "'#pragma'"
    return f"'{tok.value}'"


def _syntax_error(state: _State, exc: UnexpectedInput) -> CompileError:
    diags = state.diags
    if isinstance(exc, UnexpectedCharacters):
        pos = exc.pos
        ch = state.text[pos] if pos < len(state.text) else ""
        shown = f"'{ch}'" if ch.isprintable() and ch not in " '" else f"U+{ord(ch or chr(0)):04X}"
        return diags.fatal(f"unexpected character {shown}", _span_at(state, pos))
    assert isinstance(exc, UnexpectedToken)
    tok = exc.token
    expected = set(exc.expected)
    # The token before the bad one (the bad one went through the postlexer unless the
    # contextual lexer rejected it first).
    prev = state.before if tok is state.last else state.last
    at_eof = tok.type == "$END"
    tok_span = _span_at(state, tok.start_pos, len(tok.value)) if not at_eof else None
    after_prev = _span_at(state, prev.end_pos) if prev is not None else _span_at(state, 0)

    # `Foo x;` with Foo not a type: the parser sees two identifiers in a row.
    if tok.type == "IDENT" and "IDENT" not in expected and "TYPE_NAME" in expected:
        return diags.fatal(f"unknown type name '{tok.value}'", tok_span)
    if (tok.type == "IDENT" and prev is not None and prev.type == "IDENT"
            and prev is state.stmt_first and prev.value not in BUILTIN_TYPES):
        return diags.fatal(f"unknown type name '{prev.value}'",
                           _span_at(state, prev.start_pos, len(prev.value)))

    # A keyword where a statement starts but that keyword cannot: `if (c) else;`, `switch`.
    if tok.type == "RESERVED" and (prev is None or prev.type in _STMT_BOUNDARY):
        word = tok.value
        if word == "else":
            return diags.fatal("'else' without a matching 'if'", tok_span)
        if word in _UNSUPPORTED:
            return diags.fatal(f"'{word}' statements are not supported", tok_span)
        return diags.fatal(f"unexpected keyword '{word}'", tok_span)

    # An initializer list's '{' (after '=' or ',') closes like a parenthesis, unlike a block.
    in_init = (bool(state.brackets) and state.brackets[-1].type == "LBRACE"
               and state.bracket_after[-1] in ("ASSIGN", "COMMA"))
    if at_eof and state.brackets and (state.brackets[-1].type != "LBRACE" or in_init):
        closer = _OPENERS[state.brackets[-1].type]
        return diags.fatal(f"unexpected end of file: expected '{closer}'",
                           _span_at(state, len(state.text)))

    # Inside `( ... `, `[ ... ` or `= { ...`: the closer is what is missing (`f(1 2)`,
    # `(float3 0`), except in a for header, where a missing ';' is likelier.
    if state.brackets and (state.brackets[-1].type in ("LPAR", "LSQB") or in_init):
        opener = state.brackets[-1]
        closer = _OPENERS[opener.type]
        closer_term = {")": "RPAR", "]": "RSQB", "}": "RBRACE"}[closer]
        in_for = state.bracket_after[-1] == "FOR" and "SEMI" in expected
        if closer_term in expected and not in_for:
            return diags.fatal(
                f"expected '{closer}'", tok_span,
                labels=[Label(_span_at(state, opener.start_pos),
                              f"to match this '{opener.value}'")])

    # After `}` only a struct definition needs ';' (then ';' is the one thing expected).
    struct_end = prev is not None and prev.type == "RBRACE" and expected == {"SEMI"}
    after_stmt = prev is not None and prev.type in ("SEMI", "LBRACE", "RBRACE")
    if "SEMI" in expected and prev is not None and (
            (tok is not state.stmt_first and not after_stmt) or struct_end):
        if struct_end:
            what = "struct definition"
        else:
            first = state.stmt_first
            kind = first.type if first is not None and first is not tok else ""
            if kind in _DECL_STARTERS:
                what = "declaration"
            elif kind == "RETURN":
                what = "return statement"
            elif kind in ("BREAK", "CONTINUE", "DISCARD"):
                what = f"'{first.value}'"
            else:
                what = "expression"
        return diags.fatal(f"expected ';' after {what}", after_prev)

    if at_eof and state.brackets:
        closer = _OPENERS[state.brackets[-1].type]
        return diags.fatal(f"unexpected end of file: expected '{closer}'",
                           _span_at(state, len(state.text)))

    if at_eof:
        return diags.fatal("unexpected end of file", _span_at(state, len(state.text)))

    if prev is not None and prev.type in ("TYPE_NAME", "RESOURCE_TYPE") and "IDENT" in expected:
        return diags.fatal(f"expected identifier, found {_describe(tok)}", tok_span)
    if _EXPR_START <= expected:
        return diags.fatal(f"expected expression, found {_describe(tok)}", tok_span)
    spelled = sorted({s for s in (_spell(t, state.literals) for t in expected) if s})
    if 1 <= len(spelled) <= 3:
        alts = spelled[0] if len(spelled) == 1 else ", ".join(spelled[:-1]) + " or " + spelled[-1]
        return diags.fatal(f"expected {alts}, found {_describe(tok)}", tok_span)
    return diags.fatal(f"unexpected {_describe(tok)}", tok_span)


__all__ = [
    "BUILTIN_TYPES", "NESTING_LIMIT", "RESOURCE_TYPES", "build_lark", "parse", "parse_tables",
    "parse_with",
]
