"""Records: frozen, slotted value classes that are cheap to *define*.

The AST, the IR and the types are about eighty small immutable classes.  `dataclasses` builds
each one by compiling half a dozen generated methods, which costs about 0.4 ms a class -- over
30 ms of every `hlslc` process, more than the whole compilation of the reference shader.  A
`Record` subclass gets the same behaviour (keyword or positional construction with defaults,
frozen attributes, `__slots__`, value equality and hashing over the compared fields, a readable
repr) from generic methods, and compiles only its `__init__`, lazily, the first time the class
is instantiated.

    class Name(Record):
        name: str
        span: Span | None = field(default=None, compare=False, repr=False)

Fields are the class's annotations (inherited fields first).  A class whose body sets
`__slots__ = ()` itself is an abstract base: its annotations are hints, not fields.
`class Var(Record, eq=False)` keeps identity equality and hashing; `frozen=False` makes a
mutable record (not hashable unless `eq=False`), for the lowerer's symbol tables.
`replace(obj, **changes)` and `fields(obj)` stand in for their `dataclasses` namesakes.
"""

from __future__ import annotations

from types import FunctionType


class _Field:
    __slots__ = ("default", "factory", "compare", "repr")

    def __init__(self, default: object, compare: bool, repr: bool, factory=None) -> None:
        self.default = default
        self.factory = factory
        self.compare = compare
        self.repr = repr


_MISSING = object()


def field(*, default: object = _MISSING, default_factory=None, compare: bool = True,
          repr: bool = True) -> object:
    """A field with options, as `dataclasses.field`."""
    return _Field(default, compare, repr, default_factory)


class _RecordMeta(type):
    def __new__(mcls, name, bases, ns, eq: bool = True, frozen: bool = True):
        if "__slots__" in ns:  # an abstract base: annotations only document its subclasses
            return super().__new__(mcls, name, bases, ns)
        inherited: dict[str, _Field] = {}
        for base in reversed(bases):
            inherited.update(getattr(base, "_field_specs", {}))
        own: dict[str, _Field] = {}
        for fname, ann in ns.get("__annotations__", {}).items():
            if isinstance(ann, str) and ann.startswith("ClassVar"):
                continue
            value = ns.pop(fname, _MISSING)
            own[fname] = value if isinstance(value, _Field) else _Field(value, True, True)
        specs = {**inherited, **own}
        ns["__slots__"] = tuple(f for f in own if f not in inherited)
        ns["_field_specs"] = specs
        ns["_fields"] = tuple(specs)
        ns["_compared"] = tuple(f for f, s in specs.items() if s.compare)
        ns["_shown"] = tuple(f for f, s in specs.items() if s.repr)
        ns["__match_args__"] = tuple(specs)
        if not eq:
            ns["__eq__"] = object.__eq__
            ns["__hash__"] = object.__hash__
        if not frozen:
            ns["__setattr__"] = object.__setattr__
            ns["__delattr__"] = object.__delattr__
            if eq:
                ns["__hash__"] = None  # mutable values are not hashable (as in dataclasses)
        if "__init__" not in ns:
            ns["__init__"] = _lazy_init
        return super().__new__(mcls, name, bases, ns)


class Record(metaclass=_RecordMeta):
    """Base of frozen value classes; see the module docstring."""

    __slots__ = ()
    _fields: tuple[str, ...] = ()
    _field_specs: dict[str, _Field] = {}
    _compared: tuple[str, ...] = ()
    _shown: tuple[str, ...] = ()

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"cannot assign to field '{name}' of frozen {type(self).__name__}")

    def __delattr__(self, name: str) -> None:
        raise AttributeError(f"cannot delete field '{name}' of frozen {type(self).__name__}")

    def __eq__(self, other: object) -> bool:
        if other.__class__ is not self.__class__:
            return NotImplemented
        return all(getattr(self, f) == getattr(other, f) for f in self._compared)

    def __hash__(self) -> int:
        return hash((self.__class__.__name__,) + tuple(getattr(self, f) for f in self._compared))

    def __repr__(self) -> str:
        inner = ", ".join(f"{f}={getattr(self, f)!r}" for f in self._shown)
        return f"{type(self).__name__}({inner})"

    def __reduce__(self):
        return (type(self), tuple(getattr(self, f) for f in self._fields))


def _lazy_init(self, *args: object, **kwargs: object) -> None:
    # The first instantiation of a record class compiles its own __init__ and installs it.
    # `type(self)` may be a subclass (super().__init__ from a hand-written __init__), so find
    # the class this stub was installed on.
    for cls in type(self).__mro__:
        if cls.__dict__.get("__init__") is _lazy_init:
            break
    init = _make_init(cls)
    cls.__init__ = init
    init(self, *args, **kwargs)


def _make_init(cls: type) -> object:
    specs = cls._field_specs
    if not any(spec.factory is not None for spec in specs.values()):
        return _init_from_template(cls.__name__, tuple(specs), specs)
    params, body, env = [], [], {"_set": object.__setattr__, "_MISSING": _MISSING}
    for i, (fname, spec) in enumerate(specs.items()):
        if spec.factory is not None:
            env[f"_f{i}"] = spec.factory
            params.append(f"{fname}=_MISSING")
            body.append(f"    if {fname} is _MISSING:\n        {fname} = _f{i}()")
        elif spec.default is _MISSING:
            params.append(fname)
        else:
            env[f"_d{i}"] = spec.default
            params.append(f"{fname}=_d{i}")
        body.append(f"    _set(self, {fname!r}, {fname})")
    src = f"def __init__(self, {', '.join(params)}):\n" + ("\n".join(body) or "    pass") + "\n"
    exec(compile(src, f"<record {cls.__name__}>", "exec"), env)  # noqa: S102 -- our own source
    return env["__init__"]


# Compiling an __init__ per class costs ~70 us; renaming a compiled template costs ~2 us.  A
# template for n fields is `def __init__(self, f0, ..): _set(self, 'f0', f0); ...`; a record's
# __init__ is that code object with the parameter names and the attribute-name constants
# replaced by the record's field names, and its defaults attached as __defaults__.
_TEMPLATES: dict[int, object] = {}
_GLOBALS = {"_set": object.__setattr__}


def _template(n: int):
    code = _TEMPLATES.get(n)
    if code is None:
        names = [f"f{i}" for i in range(n)]
        body = "".join(f"    _set(self, {name!r}, {name})\n" for name in names) or "    pass\n"
        src = f"def __init__(self{''.join(', ' + name for name in names)}):\n{body}"
        namespace: dict = {}
        exec(compile(src, "<record template>", "exec"), _GLOBALS, namespace)  # noqa: S102
        code = _TEMPLATES[n] = namespace["__init__"].__code__
    return code


def _init_from_template(name: str, names: tuple[str, ...], specs) -> object:
    code = _template(len(names))
    renamed = {f"f{i}": real for i, real in enumerate(names)}
    code = code.replace(
        co_varnames=("self",) + names + code.co_varnames[len(names) + 1:],
        co_consts=tuple(renamed.get(c, c) if isinstance(c, str) else c for c in code.co_consts),
        co_name="__init__", co_qualname=f"{name}.__init__")
    defaults = tuple(specs[f].default for f in names if specs[f].default is not _MISSING)
    return FunctionType(code, _GLOBALS, "__init__", defaults or None)


def fields(obj: Record | type) -> tuple[str, ...]:
    """The field names of a record (instance or class), in order."""
    return obj._fields


def replace(obj: Record, **changes: object) -> Record:
    """A copy of `obj` with some fields changed."""
    values = {f: getattr(obj, f) for f in obj._fields}
    unknown = set(changes) - set(values)
    if unknown:
        raise TypeError(f"{type(obj).__name__} has no field(s) {sorted(unknown)}")
    values.update(changes)
    return type(obj)(**values)
