"""Friendly syntax errors: an LALR parser's "unexpected token" -> the message a person needs.

Stage: called by hlslc/front/parser.py when either parser path stops (imported only then: a
parse that succeeds never loads this).  `syntax_error(state, exc)` reports exactly one fatal
diagnostic and returns the `CompileError` to raise.  What it relies on and guarantees:

- It reads the postlexer's record in `State` (the last two tokens, the first token of the
  statement, the open brackets and what came before each), so the wording depends only on
  the tokens, never on which path (tables or Lark) ran.
- Its guesses go from specific to general: an unknown type name, a keyword out of place, a
  missing closer, a missing ';' (worded by what the statement is), then "expected X, found
  Y" when three or fewer terminals would do, else "unexpected Y".  The span is the bad
  token's, or the point just after the previous token for a missing ';'.
"""

from __future__ import annotations

from hlslc.diagnostics import CompileError, Label
from hlslc.front.build import BUILTIN_TYPES, OPENERS, RESERVED, RESOURCE_TYPES, State, span_at
from hlslc.front.lexer import Token, UnexpectedCharacters, UnexpectedInput, UnexpectedToken

# Keywords that start a declaration (used to word "expected ';' after declaration").
_DECL_STARTERS = frozenset((
    "TYPE_NAME", "RESOURCE_TYPE", "STATIC", "CONST", "UNIFORM", "EXTERN", "VOLATILE",
    "ROW_MAJOR", "COLUMN_MAJOR", "PRECISE", "GROUPSHARED", "SHARED", "INLINE",
    "NOINTERPOLATION", "LINEAR", "CENTROID", "NOPERSPECTIVE", "SAMPLE", "SNORM", "UNORM",
    "TYPEDEF",
))  # fmt: skip
_UNSUPPORTED = frozenset(("switch", "case", "default", "goto"))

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
    if t == "RESERVED" or (t == "IDENT" and tok.value in RESERVED):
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


def syntax_error(state: State, exc: UnexpectedInput) -> CompileError:
    diags = state.diags
    if isinstance(exc, UnexpectedCharacters):
        pos = exc.pos
        ch = state.text[pos] if pos < len(state.text) else ""
        shown = f"'{ch}'" if ch.isprintable() and ch not in " '" else f"U+{ord(ch or chr(0)):04X}"
        return diags.fatal(f"unexpected character {shown}", span_at(state, pos))
    assert isinstance(exc, UnexpectedToken)
    tok = exc.token
    expected = set(exc.expected)
    # The token before the bad one (the bad one went through the postlexer unless the
    # contextual lexer rejected it first).
    prev = state.before if tok is state.last else state.last
    at_eof = tok.type == "$END"
    tok_span = span_at(state, tok.start_pos, len(tok.value)) if not at_eof else None
    after_prev = span_at(state, prev.end_pos) if prev is not None else span_at(state, 0)

    # `Foo x;` with Foo not a type: the parser sees two identifiers in a row.
    if tok.type == "IDENT" and "IDENT" not in expected and "TYPE_NAME" in expected:
        return diags.fatal(f"unknown type name '{tok.value}'", tok_span)
    if (tok.type == "IDENT" and prev is not None and prev.type == "IDENT"
            and prev is state.stmt_first and prev.value not in BUILTIN_TYPES):
        return diags.fatal(f"unknown type name '{prev.value}'",
                           span_at(state, prev.start_pos, len(prev.value)))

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
        closer = OPENERS[state.brackets[-1].type]
        return diags.fatal(f"unexpected end of file: expected '{closer}'",
                           span_at(state, len(state.text)))

    # Inside `( ... `, `[ ... ` or `= { ...`: the closer is what is missing (`f(1 2)`,
    # `(float3 0`), except in a for header, where a missing ';' is likelier.
    if state.brackets and (state.brackets[-1].type in ("LPAR", "LSQB") or in_init):
        opener = state.brackets[-1]
        closer = OPENERS[opener.type]
        closer_term = {")": "RPAR", "]": "RSQB", "}": "RBRACE"}[closer]
        in_for = state.bracket_after[-1] == "FOR" and "SEMI" in expected
        if closer_term in expected and not in_for:
            return diags.fatal(
                f"expected '{closer}'", tok_span,
                labels=[Label(span_at(state, opener.start_pos),
                              f"to match this '{opener.value}'")])

    # After `}` only a struct definition needs ';' (then ';' is the one thing expected).
    # (or a declarator: `struct { ... } s;`)
    struct_end = prev is not None and prev.type == "RBRACE" and expected - {"IDENT"} == {"SEMI"}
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
        closer = OPENERS[state.brackets[-1].type]
        return diags.fatal(f"unexpected end of file: expected '{closer}'",
                           span_at(state, len(state.text)))

    if at_eof:
        return diags.fatal("unexpected end of file", span_at(state, len(state.text)))

    if prev is not None and prev.type in ("TYPE_NAME", "RESOURCE_TYPE") and "IDENT" in expected:
        return diags.fatal(f"expected identifier, found {_describe(tok)}", tok_span)
    if _EXPR_START <= expected:
        return diags.fatal(f"expected expression, found {_describe(tok)}", tok_span)
    spelled = sorted({s for s in (_spell(t, state.literals) for t in expected) if s})
    if 1 <= len(spelled) <= 3:
        alts = spelled[0] if len(spelled) == 1 else ", ".join(spelled[:-1]) + " or " + spelled[-1]
        return diags.fatal(f"expected {alts}, found {_describe(tok)}", tok_span)
    return diags.fatal(f"unexpected {_describe(tok)}", tok_span)
