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
Annotations marked `ClassVar[...]` are class attributes, not fields; a `__post_init__`
method runs after the fields are set (as in dataclasses).  Needs Python 3.11+
(`CodeType.replace(co_qualname=...)`), as pyproject.toml declares; tests/test_record.py pins
each behaviour against `dataclasses`.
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
_CLASSVAR = ("ClassVar", "typing.ClassVar")


def field(*, default: object = _MISSING, default_factory=None, compare: bool = True,
          repr: bool = True) -> object:
    """A field with options, as `dataclasses.field`."""
    return _Field(default, compare, repr, default_factory)


class _RecordMeta(type):
    def __new__(mcls, name, bases, ns, eq: bool = True, frozen: bool = True):
        if "__slots__" in ns:  # an abstract base: annotations only document its subclasses
            return type.__new__(mcls, name, bases, ns)
        # (Every class of the AST and the IR comes through here at import: kept lean.)
        if len(bases) == 1:
            inherited: dict[str, _Field] = getattr(bases[0], "_field_specs", {})
        else:
            inherited = {}
            for base in reversed(bases):
                inherited.update(getattr(base, "_field_specs", {}))
        specs = dict(inherited)  # inherited fields first; a redefined one keeps its place
        slots = []
        for fname, ann in ns.get("__annotations__", {}).items():
            # `ClassVar[...]`, as a string (`from __future__ import annotations`, which every
            # hlslc module uses) or as the typing object (a module without that import)
            if (ann if isinstance(ann, str) else repr(ann)).startswith(_CLASSVAR):
                continue
            value = ns.pop(fname, _MISSING)
            if fname not in inherited:
                slots.append(fname)
            specs[fname] = value if isinstance(value, _Field) else _Field(value, True, True)
        ns["__slots__"] = tuple(slots)
        ns["_field_specs"] = specs
        ns["_fields"] = ns["__match_args__"] = tuple(specs)
        ns["_compared"] = tuple([f for f, s in specs.items() if s.compare])
        ns["_shown"] = tuple([f for f, s in specs.items() if s.repr])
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
        return type.__new__(mcls, name, bases, ns)

    @property
    def __signature__(cls):
        """What `inspect.signature(cls)` shows: the parameters of the generated `__init__`
        (made now if no instance was made yet: the lazy stub takes `*args, **kwargs`)."""
        import inspect

        for klass in cls.__mro__:
            init = klass.__dict__.get("__init__")
            if init is _lazy_init:
                klass.__init__ = _make_init(klass)
            if init is not None:
                break
        sig = inspect.signature(cls.__init__)
        return sig.replace(parameters=tuple(sig.parameters.values())[1:])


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
    # The first instantiation of a record class makes its own __init__ and installs it.
    # `type(self)` may be a subclass (super().__init__ from a hand-written __init__), so find
    # the class this stub was installed on.
    for cls in type(self).__mro__:
        if cls.__dict__.get("__init__") is _lazy_init:
            break
    init = _make_init(cls)
    cls.__init__ = init
    init(self, *args, **kwargs)


# A record's __init__ is a template for its number of fields,
# `def __init__(self, f0, ..): _set(self, 'f0', f0); ...`, with the parameter names and the
# attribute-name constants of its code object replaced by the record's field names and its
# defaults attached as __defaults__: about 2 us a class, where compiling source costs ~100 us
# (a millisecond or more of every process).  The templates below are written out so that
# they come compiled in the .pyc; records with more fields compile theirs once.
_set = object.__setattr__
_GLOBALS = {"_set": _set}


def _make_init(cls: type) -> object:
    specs = cls._field_specs
    names = tuple(specs)
    factories = tuple((f, s.factory) for f, s in specs.items() if s.factory is not None)
    defaults = tuple(_MISSING if s.factory is not None else s.default
                     for s in specs.values() if s.factory is not None or s.default is not _MISSING)
    if any(specs[f].default is _MISSING and specs[f].factory is None
           for f in names[len(names) - len(defaults):]):
        raise TypeError(f"{cls.__name__}: a field without a default follows one with a default")
    init = _renamed_template(cls.__name__, names, defaults)
    post_init = getattr(cls, "__post_init__", None)
    if not factories and post_init is None:
        return init

    # A field left out gets _MISSING from the template, then a fresh value from its factory;
    # then `__post_init__` runs, as in dataclasses.
    def __init__(self, *args: object, **kwargs: object) -> None:
        init(self, *args, **kwargs)
        for fname, factory in factories:
            if getattr(self, fname) is _MISSING:
                _set(self, fname, factory())
        if post_init is not None:
            post_init(self)

    __init__.__qualname__ = f"{cls.__name__}.__init__"
    __init__.__wrapped__ = init  # inspect.signature shows the real parameters
    return __init__


def _template(n: int):
    """The template for `n` fields, named `__init__`, and whether its constants are exactly
    (None, 'f0', ..., 'f{n-1}') -- then renaming replaces them by position."""
    ready = _READY.get(n)
    if ready is None:
        code = _TEMPLATES.get(n)
        if code is None:
            names = [f"f{i}" for i in range(n)]
            body = "".join(f"    _set(self, {name!r}, {name})\n" for name in names) or "    pass\n"
            src = f"def __init__(self{''.join(', ' + name for name in names)}):\n{body}"
            namespace: dict = {}
            exec(compile(src, "<record template>", "exec"), _GLOBALS, namespace)  # noqa: S102
            code = namespace["__init__"].__code__
        code = code.replace(co_name="__init__", co_qualname="__init__")  # once per count
        positional = code.co_consts == (None, *(f"f{i}" for i in range(n)))
        ready = _READY[n] = (code, positional)
    return ready


_READY: dict[int, tuple] = {}


def _renamed_template(name: str, names: tuple[str, ...], defaults: tuple) -> object:
    # Only the parameter names and the attribute-name constants change per class (replacing
    # co_name/co_qualname too would triple the cost: they are set once per template above,
    # and the function's own __qualname__ is what messages show).
    code, positional = _template(len(names))
    if positional:
        consts = (None, *names)
    else:  # another compiler's constant layout: rename by value
        renamed = {f"f{i}": real for i, real in enumerate(names)}
        consts = tuple(renamed.get(c, c) if isinstance(c, str) else c for c in code.co_consts)
    code = code.replace(co_varnames=("self",) + names + code.co_varnames[len(names) + 1:],
                        co_consts=consts)
    init = FunctionType(code, _GLOBALS, "__init__", defaults or None)
    init.__qualname__ = f"{name}.__init__"
    return init


# --- the templates (generated; keep the pattern) ---


def _init0(self):
    pass


def _init1(self, f0):
    _set(self, 'f0', f0)


def _init2(self, f0, f1):
    _set(self, 'f0', f0)
    _set(self, 'f1', f1)


def _init3(self, f0, f1, f2):
    _set(self, 'f0', f0)
    _set(self, 'f1', f1)
    _set(self, 'f2', f2)


def _init4(self, f0, f1, f2, f3):
    _set(self, 'f0', f0)
    _set(self, 'f1', f1)
    _set(self, 'f2', f2)
    _set(self, 'f3', f3)


def _init5(self, f0, f1, f2, f3, f4):
    _set(self, 'f0', f0)
    _set(self, 'f1', f1)
    _set(self, 'f2', f2)
    _set(self, 'f3', f3)
    _set(self, 'f4', f4)


def _init6(self, f0, f1, f2, f3, f4, f5):
    _set(self, 'f0', f0)
    _set(self, 'f1', f1)
    _set(self, 'f2', f2)
    _set(self, 'f3', f3)
    _set(self, 'f4', f4)
    _set(self, 'f5', f5)


def _init7(self, f0, f1, f2, f3, f4, f5, f6):
    _set(self, 'f0', f0)
    _set(self, 'f1', f1)
    _set(self, 'f2', f2)
    _set(self, 'f3', f3)
    _set(self, 'f4', f4)
    _set(self, 'f5', f5)
    _set(self, 'f6', f6)


def _init8(self, f0, f1, f2, f3, f4, f5, f6, f7):
    _set(self, 'f0', f0)
    _set(self, 'f1', f1)
    _set(self, 'f2', f2)
    _set(self, 'f3', f3)
    _set(self, 'f4', f4)
    _set(self, 'f5', f5)
    _set(self, 'f6', f6)
    _set(self, 'f7', f7)


def _init9(self, f0, f1, f2, f3, f4, f5, f6, f7, f8):
    _set(self, 'f0', f0)
    _set(self, 'f1', f1)
    _set(self, 'f2', f2)
    _set(self, 'f3', f3)
    _set(self, 'f4', f4)
    _set(self, 'f5', f5)
    _set(self, 'f6', f6)
    _set(self, 'f7', f7)
    _set(self, 'f8', f8)


def _init10(self, f0, f1, f2, f3, f4, f5, f6, f7, f8, f9):
    _set(self, 'f0', f0)
    _set(self, 'f1', f1)
    _set(self, 'f2', f2)
    _set(self, 'f3', f3)
    _set(self, 'f4', f4)
    _set(self, 'f5', f5)
    _set(self, 'f6', f6)
    _set(self, 'f7', f7)
    _set(self, 'f8', f8)
    _set(self, 'f9', f9)


def _init11(self, f0, f1, f2, f3, f4, f5, f6, f7, f8, f9, f10):
    _set(self, 'f0', f0)
    _set(self, 'f1', f1)
    _set(self, 'f2', f2)
    _set(self, 'f3', f3)
    _set(self, 'f4', f4)
    _set(self, 'f5', f5)
    _set(self, 'f6', f6)
    _set(self, 'f7', f7)
    _set(self, 'f8', f8)
    _set(self, 'f9', f9)
    _set(self, 'f10', f10)


def _init12(self, f0, f1, f2, f3, f4, f5, f6, f7, f8, f9, f10, f11):
    _set(self, 'f0', f0)
    _set(self, 'f1', f1)
    _set(self, 'f2', f2)
    _set(self, 'f3', f3)
    _set(self, 'f4', f4)
    _set(self, 'f5', f5)
    _set(self, 'f6', f6)
    _set(self, 'f7', f7)
    _set(self, 'f8', f8)
    _set(self, 'f9', f9)
    _set(self, 'f10', f10)
    _set(self, 'f11', f11)


_TEMPLATES: dict[int, object] = {
    n: f.__code__ for n, f in enumerate((_init0, _init1, _init2, _init3, _init4, _init5, _init6,
                                         _init7, _init8, _init9, _init10, _init11, _init12))
}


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
