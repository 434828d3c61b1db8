"""Generators of variants read the model's values (after every stated value) and report their errors in place."""

from __future__ import annotations

import pytest

from mrdamper.errors import MrdamperError, ParameterError
from mrdamper.sysml.criteria import parse as parse_criterion
from mrdamper.sysml.elements import Block, Requirement, ValueProperty
from mrdamper.verify.variants import Assignment, Variant, apply, thresholds


def _block() -> Block:
    return Block(id="Car", name="Car", values=[ValueProperty(name="mass", unit="kg", default=1000.0),
                                               ValueProperty(name="length", unit="m", default=0.0)])


def _value(block: Block, name: str) -> float:
    return next(v.default for v in block.values if v.name == name)


def _variant(name: str, *, extends: str | None = None, generate: tuple[str, ...] = (),
             values: dict[str, str] | None = None) -> Variant:
    file = f"variants/{name}.yaml"
    return Variant(name, "", False, extends, [(g, file, 3) for g in generate],
                   [Assignment(path, raw, "", file, 5) for path, raw in (values or {}).items()], file)


def _length_from_mass(read) -> dict[str, tuple[float, str, str]]:  # noqa: ANN001 - the reader
    return {"Car.length": (read("Car.mass", "t") * 2.0, "m", "twice the mass in tonnes")}


def test_a_generator_reads_the_value_a_later_variant_of_the_chain_states():
    block = _block()
    chain = [_variant("designed", generate=("length",)), _variant("heavy", extends="designed",
                                                                   values={"Car.mass": "1500 kg"})]
    apply([block], chain, {"length": _length_from_mass})
    assert _value(block, "mass") == 1500.0
    assert _value(block, "length") == pytest.approx(3.0)  # read in the unit it asked for (t)


def test_a_value_the_chain_states_after_the_generator_is_kept():
    block = _block()
    chain = [_variant("designed", generate=("length",)), _variant("fixed", extends="designed",
                                                                   values={"Car.length": "7 m"})]
    apply([block], chain, {"length": _length_from_mass})
    assert _value(block, "length") == 7.0


@pytest.mark.parametrize(("generator", "words"), [
    (lambda read: {"Car.length": (read("Car.mas", "kg"), "m", "")}, "reads 'Car.mas'"),
    (lambda read: {"Car.length": (read("Car.mass", "V"), "m", "")}, "cannot convert"),
    (lambda read: (_ for _ in ()).throw(ParameterError("must be positive", element="force")),
     "force: must be positive"),
])
def test_a_generator_error_names_the_variant_file_and_line_and_the_generator(generator, words):
    with pytest.raises(MrdamperError) as err:
        apply([_block()], [_variant("designed", generate=("length",))], {"length": generator})
    text = str(err.value)
    assert "variants/designed.yaml:3" in text and "generator 'length'" in text and words in text
    if "Car.mas'" in words:
        assert "did you mean 'Car.mass'" in text


def _requirement(rid: str, criterion: str) -> Requirement:
    return Requirement(id=rid, name=rid, text="The length shall be limited.", level="component",
                       criterion=parse_criterion(criterion))


def test_a_generator_reads_a_requirements_threshold_in_the_unit_it_asks_for():
    block = _block()
    limits = thresholds([_requirement("REQ-L", "Car.length <= 80 mm"), _requirement("REQ-R", "Car.mass in [1, 2] t")])
    assert limits == {"REQ-L": (80.0, "mm")}  # an interval has no one threshold
    apply([block], [_variant("designed", generate=("length",))],
          {"length": lambda read: {"Car.length": (read("REQ-L", "m") / 2, "m", "half the limit")}}, limits)
    assert _value(block, "length") == pytest.approx(0.04)
    with pytest.raises(MrdamperError, match="requirement with one threshold"):
        apply([_block()], [_variant("designed", generate=("length",))],
              {"length": lambda read: {"Car.length": (read("REQ-R", "t"), "m", "")}}, limits)
