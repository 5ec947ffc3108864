"""Lex: preprocessed HLSL text -> tokens, as Lark's contextual lexer would produce them.

The terminals come from the generated tables (_tables.py, from grammar.lark); this module
only runs them.  `Lexer.lex(text, stack)` is a generator the LALR driver (lalr.py) pulls from;
`stack` is the driver's state stack, read when each token is made, which is exactly when
Lark's contextual lexer looks at the parser state.

How it matches Lark's contextual lexer with one regular expression:
- Lark gives each parser state its own scanner over the terminals that state accepts (plus
  the ignored ones and IDENT, which the postlexer always wants), tried in one fixed order,
  first match winning.  One master regex over all terminals in that same order finds the
  first terminal that matches at all; when the current state accepts it, the state's own
  scanner would have found the same one (every terminal before it failed), so it is the
  answer.  Compiling the master costs about 1 ms; Lark's per-state scanners cost ~50 ms.
- Keywords are folded into IDENT (as in Lark): `if` is IF only in a state that accepts IF,
  else an IDENT (which the postlexer retypes to RESERVED).
- Otherwise (rare: `>>` closing two template argument lists, where only `>` is accepted)
  the state's terminals are tried one by one in the same order.  When none matches, Lark
  re-lexes the spot with all terminals to name the unexpected token; so does this lexer,
  raising `UnexpectedToken` with the expected set of that state's scanner (from the tables).
  When no terminal matches at all: `UnexpectedCharacters`.

Invariants: tokens carry offsets into `text` (start_pos, end_pos); ignored terminals
(whitespace, comments) never reach the parser; nothing here recurses.
"""

from __future__ import annotations

import re


class Token:
    """One token: its terminal name, text and offsets into the parsed text."""

    __slots__ = ("type", "value", "start_pos", "end_pos")

    # Lark's parser builds its end-of-input token from the last token's position fields
    # (only on the Lark path of parser.py); the builder uses offsets only.
    line = column = end_line = end_column = None

    def __init__(self, type: str, value: str, start_pos: int, end_pos: int) -> None:
        self.type = type
        self.value = value
        self.start_pos = start_pos
        self.end_pos = end_pos

    def __repr__(self) -> str:
        return f"Token({self.type!r}, {self.value!r}, {self.start_pos})"


class UnexpectedInput(Exception):
    """A syntax error, before it is worded (parser._syntax_error words it)."""


class UnexpectedCharacters(UnexpectedInput):
    """No terminal matches at `pos`."""

    def __init__(self, pos: int) -> None:
        super().__init__(f"no terminal matches at offset {pos}")
        self.pos = pos


class UnexpectedToken(UnexpectedInput):
    """`token` cannot come next; `expected` are the terminals that could have."""

    def __init__(self, token: Token, expected: frozenset[str]) -> None:
        super().__init__(f"unexpected {token.type} at offset {token.start_pos}")
        self.token = token
        self.expected = expected


class Lexer:
    """The compiled terminals of one grammar (built once per process)."""

    def __init__(self, tables, rows) -> None:
        """`tables`: the _tables module; `rows`: state -> {symbol: action} (lalr.Rows)."""
        self.terminals = tables.TERMINALS
        # The string terminals at the end of the order (all punctuation, here) share one group:
        # that halves the master's compile time; the matched text names the terminal.
        literals = tables.LITERALS
        split = len(self.terminals)
        while split and self.terminals[split - 1][0] in literals:
            split -= 1
        parts = [f"(?P<{name}>{rx})" for name, rx in self.terminals[:split]]
        self.by_text = {literals[name]: name for name, _ in self.terminals[split:]}
        if self.by_text:
            parts.append("(?P<_>" + "|".join(rx for _, rx in self.terminals[split:]) + ")")
        self.master = re.compile("|".join(parts))
        self.ignore = frozenset(tables.IGNORE)
        self.always = frozenset(tables.ALWAYS_ACCEPT)
        self.unless = tables.UNLESS
        self.rows = rows
        self.lex_expected_sets = tables.LEX_EXPECTED_SETS
        self.lex_expected = tables.LEX_EXPECTED
        self._single: dict[str, re.Pattern] = {}  # terminal -> its own regex (slow path)

    def lex(self, text: str, stack: list[int]):
        """Yield the tokens of `text`, choosing terminals by the state on top of `stack`."""
        match = self.master.match
        rows = self.rows
        ignore = self.ignore
        unless = self.unless
        by_text = self.by_text
        # The fast path knows one folding regex terminal that every state accepts (IDENT);
        # any other arrangement takes the slow path, which handles everything.
        ident = "IDENT" if "IDENT" in self.always else None
        keywords = unless.get("IDENT", {}) if ident else {}
        other_unless = any(name != ident for name in unless)
        pos = 0
        n = len(text)
        while pos < n:
            m = match(text, pos)
            if m is None:
                raise UnexpectedCharacters(pos)
            kind = m.lastgroup
            if kind == "_":
                value = m.group()
                kind = by_text[value]
            elif kind in ignore:
                pos = m.end()
                continue
            else:
                value = m.group()
            if kind == ident:
                kw = keywords.get(value)
                if kw is not None and kw in rows[stack[-1]]:
                    kind = kw
            elif kind not in rows[stack[-1]] or other_unless:
                kind, value = self._in_state(text, pos, stack[-1], kind, value)
                if kind in ignore:
                    pos += len(value)
                    continue
            end = pos + len(value)
            yield Token(kind, value, pos, end)
            pos = end

    def _in_state(self, text: str, pos: int, state: int, kind: str, value: str):
        """The slow path: the first terminal of `state`'s own scanner that matches."""
        row = self.rows[state]
        ignore = self.ignore
        always = self.always
        for name, rx in self.terminals:
            if name in row or name in ignore or name in always:
                pattern = self._single.get(name)
                if pattern is None:
                    pattern = self._single[name] = re.compile(rx)
                m = pattern.match(text, pos)
                if m is not None:
                    found = m.group()
                    words = self.unless.get(name)
                    if words is not None:
                        kw = words.get(found)
                        if kw is not None and kw in row:
                            return kw, found
                    return name, found
        # Like Lark: name the token by all terminals, expect what this state's scanner has.
        words = self.unless.get(kind)
        if words is not None and value in words:
            kind = words[value]
        expected = frozenset(self.lex_expected_sets[self.lex_expected[state]])
        raise UnexpectedToken(Token(kind, value, pos, pos + len(value)), expected)


__all__ = ["Lexer", "Token", "UnexpectedCharacters", "UnexpectedInput", "UnexpectedToken"]
