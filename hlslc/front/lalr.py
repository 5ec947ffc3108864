"""The LALR(1) driver: runs the generated table (_tables.py) over the lexer's tokens and calls
the builder's methods exactly as Lark's parser and tree builder would.

What "exactly as Lark" means here (all of it is data in _tables.RULES, read off Lark's own
tree builder by gen_tables):
- a reduction by a rule takes its `length` values off the stack; the kept ones (or all, when
  the rule keeps all) go to the builder method, with None where a `[x]` placeholder was left
  out and the children of spliced `__anon` repetition rules inlined in place;
- a `?rule` alternative without an alias whose kept children are exactly one passes that
  child through without a call;
- `__anon` rules build no node: their value is the list of their kept children;
- a token the current state has no action for raises `UnexpectedToken` with the terminals the
  state has actions for (Lark's "expected" set), after the reductions that token triggered;
- end of input is a `$END` token at the last token's position; the parse ends when a
  reduction on `$END` reaches the end state.

Invariants: no recursion (explicit stacks), so nesting depth is bounded only by memory and the
nesting limit parser.py enforces; the table is only read, so one `Parser` serves every parse.
"""

from __future__ import annotations

import sys

from hlslc.front.lexer import Token, UnexpectedToken

# How a reduction runs (see Parser.__init__): _SHAPE is the general case, the others are
# shortcuts with the same result for the two commonest shapes.
_PASS, _CALL, _SHAPE = "pass", "call", "shape"


def codes(packed: bytes):
    """A state's action codes from _tables.STATES (little-endian int16s, gen_tables.pack_codes),
    as a sequence of ints."""
    if sys.byteorder == "little":
        return memoryview(packed).cast("h")
    return [int.from_bytes(packed[i:i + 2], "little", signed=True)
            for i in range(0, len(packed), 2)]


class Rows(dict):
    """state -> {symbol: action code}; each row is built from the tables when first used
    (a parse touches a fraction of the states, and building all costs about 1 ms)."""

    __slots__ = ("_keysets", "_states")

    def __init__(self, keysets, states) -> None:
        super().__init__()
        self._keysets = keysets
        self._states = states

    def __missing__(self, state: int) -> dict[str, int]:
        keyset, packed = self._states[state]
        row = self[state] = dict(zip(self._keysets[keyset], codes(packed), strict=True))
        return row


class Parser:
    """The action/goto table of one grammar with the builder's methods bound to its rules."""

    def __init__(self, tables, builder) -> None:
        self.rows = Rows(tables.KEYSETS, tables.STATES)
        self.start_state = tables.START_STATE
        self.end_state = tables.END_STATE
        rules = []
        for origin, size, callback, expand1, include, tail in tables.RULES:
            func = getattr(builder, callback) if callback else None
            if expand1 and size == 1 and tail == 0 and include in (None, ((0, False, 0),)):
                kind = _PASS  # `?a: b`: the value stays, only the state changes
            elif include is None and func is not None and (size > 1 or not expand1) and size:
                kind = _CALL  # all children (at least one), one call
            else:
                kind = _SHAPE
            rules.append((kind, size, origin, func, include, tail, expand1))
        self.rules = tuple(rules)
        # (state below, top state, token type) -> the top state after the pass-through
        # reductions that token triggers there (filled as parses meet them)
        self.chains: dict[tuple[int, int, str], int] = {}

    def parse(self, tokens, stack: list[int]):
        """Parse the token iterator; `stack` (empty) becomes the state stack, shared with the
        lexer, which reads its top.  Returns the start rule's value."""
        rows = self.rows
        rules = self.rules
        chains = self.chains
        end_state = self.end_state
        stack.append(self.start_state)
        values: list = []
        push_state = stack.append
        push_value = values.append
        next_token = iter(tokens).__next__
        tok = None
        is_end = False
        while True:
            try:
                tok = next_token()
            except StopIteration:
                # Lark's end token borrows the last token's position.
                tok = (Token("$END", "", tok.start_pos, tok.end_pos) if tok is not None
                       else Token("$END", "", 0, 0))
                is_end = True
            ttype = tok.type
            while True:
                row = rows[stack[-1]]
                act = row.get(ttype)
                if act is None:
                    raise UnexpectedToken(tok, frozenset(s for s in row if s.isupper()))
                if act >= 0:
                    push_state(act)
                    push_value(tok)
                    break
                kind, size, origin, func, include, tail, expand1 = rules[~act]
                if kind is _PASS:
                    # A run of pass-through reductions only replaces the top state, so where
                    # it ends depends on the state below, the top and the token alone.
                    below = stack[-2]
                    key = (below, stack[-1], ttype)
                    top = chains.get(key)
                    if top is None:
                        top = rows[below][origin]
                        while True:
                            nxt = rows[top].get(ttype)
                            if nxt is None or nxt >= 0 or rules[~nxt][0] is not _PASS:
                                break
                            if is_end and top == end_state:
                                break
                            top = rows[below][rules[~nxt][2]]
                        chains[key] = top
                    stack[-1] = top
                    if is_end and top == end_state:
                        return values[-1]
                    continue
                if kind is _CALL:
                    value = func(values[-size:])
                    del stack[-size:]
                    del values[-size:]
                    push_state(rows[stack[-1]][origin])
                    push_value(value)
                    if is_end and stack[-1] == end_state:
                        return value
                    continue
                if size:
                    children = values[-size:]
                    del stack[-size:]
                    del values[-size:]
                else:
                    children = []
                if include is not None:
                    kept: list = []
                    for i, splice, nones in include:
                        if nones:
                            kept += [None] * nones
                        if not splice:
                            kept.append(children[i])
                        elif kept:
                            kept += children[i]
                        else:
                            kept = children[i]  # left recursion: grow the child's list
                    if tail:
                        kept += [None] * tail
                    children = kept
                if expand1 and len(children) == 1:
                    value = children[0]
                elif func is None:
                    value = children
                else:
                    value = func(children)
                push_state(rows[stack[-1]][origin])
                push_value(value)
                if is_end and stack[-1] == end_state:
                    return value


__all__ = ["Parser", "Rows", "codes"]
