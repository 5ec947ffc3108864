"""AST -> HLSL text, the inverse of the parser (for round-trip tests and debugging dumps).

Invariant: for every tree `t` the parser produces, `parse(unparse(t)) == t` (spans are not
compared).  Expressions get parentheses only where precedence or associativity needs them;
literals print their source text when they have one, so `1.0f` stays `1.0f`.
The printer recurses once per AST level; the parser caps AST depth (parser.NESTING_LIMIT), so
the recursion is bounded.
"""

from __future__ import annotations

from hlslc.front import ast

# Binding strength, loosest first (C's levels, plus the prefix/postfix/primary levels).
_COMMA, _ASSIGN, _COND = 1, 2, 3
_BINARY = {
    "||": 4, "&&": 5, "|": 6, "^": 7, "&": 8, "==": 9, "!=": 9,
    "<": 10, ">": 10, "<=": 10, ">=": 10, "<<": 11, ">>": 11, "+": 12, "-": 12,
    "*": 13, "/": 13, "%": 13,
}  # fmt: skip
_CAST, _UNARY, _POSTFIX, _PRIMARY = 14, 15, 16, 17


def unparse(node: ast.Node) -> str:
    """HLSL text for a TranslationUnit, declaration, statement or expression."""
    if isinstance(node, ast.Expr):
        return expr(node)
    if isinstance(node, ast.Stmt):
        return "\n".join(_stmt(node, 0)) + "\n"
    if isinstance(node, ast.TranslationUnit):
        return "".join(_decl(d) + "\n" for d in node.decls)
    return _decl(node) + "\n"


# --- expressions -------------------------------------------------------------------------------


def _level(e: ast.Expr) -> int:
    if isinstance(e, ast.Comma):
        return _COMMA
    if isinstance(e, ast.Assign):
        return _ASSIGN
    if isinstance(e, ast.Conditional):
        return _COND
    if isinstance(e, ast.Binary):
        return _BINARY[e.op]
    if isinstance(e, ast.Cast):
        return _CAST
    if isinstance(e, ast.Unary):
        return _UNARY
    if isinstance(e, (ast.Postfix, ast.Index, ast.Member, ast.MethodCall, ast.Call)):
        return _POSTFIX
    return _PRIMARY


def _sub(e: ast.Expr, need: int) -> str:
    text = expr(e)
    return f"({text})" if _level(e) < need else text


def expr(e: ast.Expr) -> str:
    if isinstance(e, ast.Name):
        return e.name
    if isinstance(e, ast.IntLit):
        return e.text or f"{e.value}{e.suffix}"
    if isinstance(e, ast.FloatLit):
        return e.text or _float_text(e.value) + e.suffix
    if isinstance(e, ast.BoolLit):
        return "true" if e.value else "false"
    if isinstance(e, ast.Binary):
        p = _BINARY[e.op]
        return f"{_sub(e.lhs, p)} {e.op} {_sub(e.rhs, p + 1)}"
    if isinstance(e, ast.Assign):
        return f"{_sub(e.target, _UNARY)} {e.op} {_sub(e.value, _ASSIGN)}"
    if isinstance(e, ast.Conditional):
        return f"{_sub(e.cond, _COND + 1)} ? {expr(e.true)} : {_sub(e.false, _COND)}"
    if isinstance(e, ast.Comma):
        return ", ".join(_sub(x, _ASSIGN) for x in e.exprs)
    if isinstance(e, ast.Unary):
        # `++`/`--` take a unary operand (not a cast); `- -x` must not become `--x`.
        operand = _sub(e.operand, _UNARY if e.op in ("++", "--") else _CAST)
        sep = " " if operand[:1] in ("+", "-") else ""
        return f"{e.op}{sep}{operand}"
    if isinstance(e, ast.Postfix):
        return f"{_sub(e.operand, _POSTFIX)}{e.op}"
    if isinstance(e, ast.Cast):
        dims = "".join(f"[{expr(d)}]" for d in e.dims)
        return f"({type_ref(e.type)}{dims}){_sub(e.operand, _CAST)}"
    if isinstance(e, ast.Call):
        callee = e.callee if isinstance(e.callee, str) else type_ref(e.callee)
        return f"{callee}({_args(e.args)})"
    if isinstance(e, ast.MethodCall):
        return f"{_member_base(e.base)}.{e.name}({_args(e.args)})"
    if isinstance(e, ast.Member):
        return f"{_member_base(e.base)}.{e.name}"
    if isinstance(e, ast.Index):
        return f"{_sub(e.base, _POSTFIX)}[{expr(e.index)}]"
    raise TypeError(f"unparse: not an expression: {type(e).__name__}")


def _member_base(base: ast.Expr) -> str:
    # `1.x` would lex as the float `1.` then `x`: a numeric literal needs parentheses.
    if isinstance(base, (ast.IntLit, ast.FloatLit)):
        return f"({expr(base)})"
    return _sub(base, _POSTFIX)


def _args(args) -> str:
    return ", ".join(_sub(a, _ASSIGN) for a in args)


def _float_text(v: float) -> str:
    if v != v or v in (float("inf"), float("-inf")):
        return "1e999" if v > 0 else "(0.0 / 0.0)"  # only for hand-made trees without text
    text = repr(v)
    return text if any(c in text for c in ".e") else text + ".0"


def type_ref(t: ast.TypeRef) -> str:
    if not t.args:
        return t.name
    args = ", ".join(type_ref(a) if isinstance(a, ast.TypeRef) else str(a) for a in t.args)
    return f"{t.name}<{args}>"


def _init(i) -> str:
    if isinstance(i, ast.InitList):
        return "{ " + ", ".join(_init(x) for x in i.items) + " }"
    return _sub(i, _ASSIGN)


# --- declarations ------------------------------------------------------------------------------


def _dims(dims) -> str:
    return "".join("[]" if d is None else f"[{expr(d)}]" for d in dims)


def _declarator(d: ast.Declarator) -> str:
    out = d.name + _dims(d.dims)
    if d.semantic is not None:
        out += f" : {d.semantic}"
    if d.packoffset is not None:
        reg, comp = d.packoffset
        out += f" : packoffset({reg}{'.' + comp if comp else ''})"
    if d.register is not None:
        out += f" : register({d.register}{', ' + d.space if d.space else ''})"
    if d.state:
        out += " { " + " ".join(f"{k} = {expr(v)};" for k, v in d.state) + " }"
    if d.init is not None:
        out += f" = {_init(d.init)}"
    return out


def _var_decl(v: ast.VarDecl) -> str:
    mods = "".join(m + " " for m in v.modifiers)
    return f"{mods}{type_ref(v.type)} {', '.join(_declarator(d) for d in v.declarators)};"


def _attrs(attrs) -> str:
    out = []
    for a in attrs:
        args = f"({', '.join(_attr_arg(x) for x in a.args)})" if a.args else ""
        out.append(f"[{a.name}{args}]")
    return " ".join(out)


def _attr_arg(x) -> str:
    if isinstance(x, float):
        return _float_text(x)
    if isinstance(x, ast.Expr):
        return expr(x)
    return str(x)


def _param(p: ast.Param) -> str:
    name = f" {p.name}" if p.name else ""  # an unnamed parameter
    out = "".join(m + " " for m in p.modifiers) + f"{type_ref(p.type)}{name}{_dims(p.dims)}"
    if p.semantic is not None:
        out += f" : {p.semantic}"
    if p.default is not None:
        out += f" = {_sub(p.default, _ASSIGN)}"
    return out


def _decl(d: ast.Node, indent: int = 0) -> str:
    pad = "    " * indent
    if isinstance(d, ast.VarDecl):
        return pad + _var_decl(d)
    if isinstance(d, ast.ResourceDecl):
        return pad + _var_decl(ast.VarDecl((), ast.TypeRef(d.kind, d.template), d.declarators))
    if isinstance(d, ast.StructDecl):
        body = "".join(f"{pad}    {_var_decl(f)}\n" for f in d.fields)
        body += "".join(_decl(m, indent + 1) + "\n" for m in d.methods)
        mods = "".join(m + " " for m in d.modifiers)
        name = f" {d.name}" if d.name else ""
        decls = ", ".join(_declarator(x) for x in d.declarators)
        return f"{pad}{mods}struct{name}\n{pad}{{\n{body}{pad}}}{' ' + decls if decls else ''};"
    if isinstance(d, ast.CBufferDecl):
        reg = f" : register({d.register})" if d.register is not None else ""
        body = "".join(f"    {_var_decl(m)}\n" for m in d.members)
        return f"{d.kind} {d.name}{reg}\n{{\n{body}}}"
    if isinstance(d, ast.Typedef):
        return f"typedef {type_ref(d.type)} {d.name}{_dims(d.dims)};"
    if isinstance(d, ast.Pragma):
        return f"#pragma {d.name}({', '.join(d.args)})"
    if isinstance(d, ast.FunctionDecl):
        head = pad + _attrs(d.attributes) + ("\n" + pad if d.attributes else "")
        head += "".join(m + " " for m in d.modifiers)
        head += f"{type_ref(d.return_type)} {d.name}({', '.join(_param(p) for p in d.params)})"
        if d.semantic is not None:
            head += f" : {d.semantic}"
        if d.body is None:
            return head + ";"
        return head + "\n" + "\n".join(_stmt(d.body, indent))
    raise TypeError(f"unparse: not a declaration: {type(d).__name__}")


# --- statements --------------------------------------------------------------------------------


def _stmt(s: ast.Stmt, indent: int) -> list[str]:
    """The lines of statement `s` at `indent` levels."""
    pad = "    " * indent
    attrs = _attrs(getattr(s, "attributes", ()))
    lead = pad + (attrs + " " if attrs else "")
    if isinstance(s, ast.Block):
        lines = [pad + "{"]
        for x in s.stmts:
            lines += _stmt(x, indent + 1)
        return lines + [pad + "}"]
    if isinstance(s, ast.DeclStmt):
        return [pad + _var_decl(s.decl)]
    if isinstance(s, ast.StructDecl):  # a local struct
        return _decl(s, indent).split("\n")
    if isinstance(s, ast.Switch):
        lines = [f"{lead}switch ({expr(s.selector)})", pad + "{"]
        for case in s.cases:
            for label in case.labels:
                lines.append(pad + ("default:" if label is None else f"case {expr(label)}:"))
            for x in case.body:
                lines += _stmt(x, indent + 1)
        return lines + [pad + "}"]
    if isinstance(s, ast.ExprStmt):
        return [pad + expr(s.expr) + ";"]
    if isinstance(s, ast.EmptyStmt):
        return [pad + ";"]
    if isinstance(s, ast.Return):
        return [pad + ("return;" if s.value is None else f"return {expr(s.value)};")]
    if isinstance(s, ast.Break):
        return [pad + "break;"]
    if isinstance(s, ast.Continue):
        return [pad + "continue;"]
    if isinstance(s, ast.Discard):
        return [pad + "discard;"]
    if isinstance(s, ast.If):
        lines = [f"{lead}if ({expr(s.cond)})"] + _body(s.then, indent)
        if s.orelse is not None:
            lines += [pad + "else"] + _body(s.orelse, indent)
        return lines
    if isinstance(s, ast.While):
        return [f"{lead}while ({expr(s.cond)})"] + _body(s.body, indent)
    if isinstance(s, ast.DoWhile):
        return [lead + "do"] + _body(s.body, indent) + [f"{pad}while ({expr(s.cond)});"]
    if isinstance(s, ast.For):
        if s.init is None:
            init = ";"
        else:
            init = _stmt(s.init, 0)[0]
        cond = expr(s.cond) if s.cond is not None else ""
        step = expr(s.step) if s.step is not None else ""
        return [f"{lead}for ({init} {cond}; {step})"] + _body(s.body, indent)
    raise TypeError(f"unparse: not a statement: {type(s).__name__}")


def _body(s: ast.Stmt, indent: int) -> list[str]:
    return _stmt(s, indent if isinstance(s, ast.Block) else indent + 1)


__all__ = ["expr", "type_ref", "unparse"]
