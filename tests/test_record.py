"""hlslc.record: frozen, slotted value classes with the behaviour of
`@dataclass(frozen=True, slots=True)`.

Every expectation below is what `dataclasses` does for the same declaration (the first test
checks that against `dataclasses` itself, so the two cannot drift apart unnoticed); the rest
pins each behaviour the AST, the IR and the types rely on.
"""

from __future__ import annotations

import copy
import dataclasses
import inspect
import pickle
import typing
from typing import ClassVar

import pytest

from hlslc.record import Record, field, fields, replace


class Point(Record):
    x: int
    y: int = 0


class Tagged(Record):
    name: str
    tags: list = field(default_factory=list)
    note: str = field(default="", compare=False, repr=False)


class Counted(Record):
    kinds: ClassVar[tuple[str, ...]] = ("a", "b")
    value: int


class Point3(Point):
    z: int = 0


class Moved(Point):
    x: int = 5  # redefined with a default: keeps its place, first


class Ident(Record, eq=False):
    name: str


class Mutable(Record, frozen=False):
    items: list = field(default_factory=list)
    count: int = 0


class Base(Record):
    """An abstract base: `__slots__ = ()` makes its annotations documentation only."""

    __slots__ = ()
    span: object


class Leaf(Base):
    value: int


class Wide(Record):  # more fields than the precompiled templates (12)
    a0: int
    a1: int
    a2: int
    a3: int
    a4: int
    a5: int
    a6: int
    a7: int
    a8: int
    a9: int
    a10: int
    a11: int
    a12: int = 12
    a13: int = 13


class WithInit(Point):
    def __init__(self, both: int) -> None:
        super().__init__(both, both * 10)


# --- against dataclasses --------------------------------------------------------------------


@dataclasses.dataclass(frozen=True, slots=True)
class DPoint:
    x: int
    y: int = 0


def test_behaves_like_the_dataclass_it_replaces():
    r, d = Point(1, 2), DPoint(1, 2)
    assert fields(r) == tuple(f.name for f in dataclasses.fields(d))
    assert Point.__match_args__ == DPoint.__match_args__ == ("x", "y")
    assert repr(r).replace("Point", "") == repr(d).replace("DPoint", "")
    assert (r == Point(1, 2)) is (d == DPoint(1, 2)) is True
    assert (r == Point(1, 3)) is (d == DPoint(1, 3)) is False
    def params(cls):
        return [(p.name, p.default) for p in inspect.signature(cls).parameters.values()]

    class Fresh(Record):  # never instantiated: its __init__ is still the lazy stub
        x: int
        y: int = 0

    assert params(Fresh) == params(Point) == params(DPoint) == [("x", inspect.Parameter.empty),
                                                                ("y", 0)]
    assert params(WithInit) == [("both", inspect.Parameter.empty)]
    with pytest.raises(dataclasses.FrozenInstanceError):
        d.x = 5
    with pytest.raises(AttributeError):
        r.x = 5


# --- fields, order, defaults -----------------------------------------------------------------


def test_field_order_is_declaration_order_inherited_first():
    assert fields(Point) == ("x", "y")
    assert fields(Point3) == ("x", "y", "z")
    assert fields(Point3(1, 2, 3)) == ("x", "y", "z")
    assert Point3(1, 2, 3).z == 3 and Point3(1, 2, 3).x == 1
    assert fields(Moved) == ("x", "y")  # redefined, not moved to the end
    assert Moved().x == 5 and Moved().y == 0


def test_positional_keyword_and_default_construction():
    assert Point(1).y == 0
    assert Point(1, 2) == Point(y=2, x=1)
    assert Point(x=3).x == 3
    with pytest.raises(TypeError, match=r"Point\.__init__\(\) missing 1 required positional "
                                        r"argument: 'x'"):
        Point()  # x has no default
    with pytest.raises(TypeError, match=r"Wide\.__init__\(\) missing 1 required positional "
                                        r"argument: 'a11'"):
        Wide(*range(11))
    with pytest.raises(TypeError):
        Point(1, 2, 3)
    with pytest.raises(TypeError):
        Point(1, x=1)
    with pytest.raises(TypeError):
        Point(1, w=2)


def test_a_field_without_default_after_one_with_is_refused():
    class Bad(Record):
        a: int = 0
        b: int

    with pytest.raises(TypeError, match="without a default follows one with a default"):
        Bad(1, 2)


def test_default_factory_gives_each_instance_its_own_value():
    a, b = Tagged("a"), Tagged("b")
    assert a.tags == [] and b.tags == []
    assert a.tags is not b.tags
    given = ["x"]
    assert Tagged("c", given).tags is given  # a value given is kept, not copied
    assert Tagged("d", tags=[1]).tags == [1]
    m1, m2 = Mutable(), Mutable()
    m1.items.append(1)
    assert m2.items == []
    # the factory wrapper still shows the real parameters
    assert list(inspect.signature(Tagged).parameters) == ["name", "tags", "note"]


def test_post_init_runs_after_the_fields_are_set():
    class Doubled(Record, frozen=False):
        a: int
        doubled: int = 0

        def __post_init__(self) -> None:
            self.doubled = 2 * self.a

    class Totalled(Record, frozen=False):
        a: int
        items: list = field(default_factory=list)
        total: int = -1

        def __post_init__(self) -> None:
            self.total = self.a + len(self.items)  # the factory has run already

    assert Doubled(4).doubled == 8
    assert Doubled(a=5, doubled=1).doubled == 10  # runs after given values too
    assert Totalled(1).total == 1 and Totalled(1, [7, 8]).total == 3


def test_classvar_annotations_are_not_fields():
    assert fields(Counted) == ("value",)
    assert Counted.kinds == ("a", "b")
    assert Counted(3).kinds == ("a", "b")
    with pytest.raises(TypeError):
        Counted(3, ("c",))
    # The same without `from __future__ import annotations` (a real typing object).
    ns = {"__annotations__": {"k": typing.ClassVar[int], "v": int}, "k": 1,
          "__module__": __name__}
    Plain = type(Record)("Plain", (Record,), ns)
    assert fields(Plain) == ("v",)
    assert Plain(2).k == 1


def test_records_have_slots_and_no_dict():
    p = Point(1, 2)
    assert not hasattr(p, "__dict__")
    assert Point.__slots__ == ("x", "y")
    assert Point3.__slots__ == ("z",)  # inherited slots are not repeated
    with pytest.raises(AttributeError):
        object.__setattr__(p, "w", 1)


def test_more_fields_than_the_precompiled_templates():
    w = Wide(*range(12))
    assert (w.a0, w.a11, w.a12, w.a13) == (0, 11, 12, 13)
    assert Wide(*range(14)) == Wide(*range(12), a12=12, a13=13)
    assert Wide(*range(14)) != Wide(*range(13), a13=99)


# --- equality, hashing, repr ------------------------------------------------------------------


def test_equality_and_hash_use_the_compared_fields():
    assert Point(1, 2) == Point(1, 2)
    assert Point(1, 2) != Point(2, 1)
    assert hash(Point(1, 2)) == hash(Point(1, 2))
    assert len({Point(1, 2), Point(1, 2), Point(2, 1)}) == 2
    # compare=False: ignored by == and hash
    assert Tagged("a", note="x") == Tagged("a", note="y")
    assert Tagged("a") != Tagged("b")
    # different classes with the same fields are not equal (as dataclasses)
    assert Point3(1, 2, 0) != Point(1, 2)
    assert Point(1, 2) != Point3(1, 2, 0)
    assert Point(1, 2).__eq__((1, 2)) is NotImplemented


def test_eq_false_keeps_identity():
    a, b = Ident("v"), Ident("v")
    assert a != b and a == a
    assert len({a, b}) == 2


def test_mutable_records_assign_and_are_unhashable():
    m = Mutable()
    m.count = 3
    assert m.count == 3
    assert m == Mutable([], 3)
    with pytest.raises(TypeError):
        hash(m)


def test_repr_shows_the_repr_fields_in_order():
    assert repr(Point(1, 2)) == "Point(x=1, y=2)"
    assert repr(Tagged("a", [1], "hidden")) == "Tagged(name='a', tags=[1])"


def test_frozen_records_refuse_assignment_and_deletion():
    p = Point(1, 2)
    with pytest.raises(AttributeError, match="cannot assign to field 'x' of frozen Point"):
        p.x = 3
    with pytest.raises(AttributeError, match="cannot delete field 'y' of frozen Point"):
        del p.y
    with pytest.raises(AttributeError):
        p.new = 1
    assert (p.x, p.y) == (1, 2)


# --- copies, pickling, replace --------------------------------------------------------------


@pytest.mark.parametrize("protocol", range(pickle.HIGHEST_PROTOCOL + 1))
def test_pickle_round_trip(protocol):
    for value in (Point(1, 2), Point3(1, 2, 3), Tagged("a", [1, 2], "n"), Wide(*range(14)),
                  Mutable([3], 4)):
        back = pickle.loads(pickle.dumps(value, protocol))
        assert type(back) is type(value)
        assert all(getattr(back, f) == getattr(value, f) for f in fields(value))
    assert pickle.loads(pickle.dumps(Tagged("a", note="n"))).note == "n"  # compare=False too


def test_copy_and_deepcopy():
    t = Tagged("a", [[1]])
    shallow, deep = copy.copy(t), copy.deepcopy(t)
    assert shallow == t == deep
    assert shallow.tags is t.tags
    assert deep.tags is not t.tags and deep.tags[0] is not t.tags[0]


def test_replace_changes_only_the_named_fields():
    p = Point3(1, 2, 3)
    q = replace(p, y=20)
    assert type(q) is Point3 and (q.x, q.y, q.z) == (1, 20, 3)
    assert (p.x, p.y, p.z) == (1, 2, 3)
    assert replace(Tagged("a", note="kept"), name="b").note == "kept"
    with pytest.raises(TypeError, match=r"no field\(s\) \['w'\]"):
        replace(p, w=1)


# --- subclassing ----------------------------------------------------------------------------


def test_abstract_base_and_subclasses():
    assert fields(Base) == ()
    assert fields(Leaf) == ("value",)
    leaf = Leaf(3)
    assert isinstance(leaf, Base) and leaf.value == 3
    with pytest.raises(TypeError):
        Leaf(3, None)  # the base's annotation is not a field


def test_hand_written_init_calling_the_generated_one():
    w = WithInit(4)
    assert (w.x, w.y) == (4, 40)
    assert fields(w) == ("x", "y")
    # the parent's generated __init__ still works for the parent itself
    assert Point(7) == Point(7, 0)


def test_pattern_matching_uses_the_fields():
    match Point3(1, 2, 3):
        case Point3(a, b, c):
            got = (a, b, c)
    assert got == (1, 2, 3)
    match Point(5):
        case Point(x=5, y=y):
            assert y == 0
        case _:
            pytest.fail("keyword pattern did not match")
