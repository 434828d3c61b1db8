from __future__ import annotations

import pytest

from mrdamper.errors import ModelError
from mrdamper.sysml.elements import Block, Part, Port, RelationKind, Requirement, ValueProperty
from mrdamper.sysml.assembly import assemble
from mrdamper.sysml.graph import DanglingReferenceError, DuplicateIdError, SystemModel


def _car() -> list:
    return [
        Block(id="Car", parts=[Part(name="wheel", type="Car.Wheel")],
              values=[ValueProperty(name="mass", unit="kg", default=1000.0)]),
        Block(id="Car.Wheel", ports=[Port(name="force_in", direction="in", unit="N")]),
        Requirement(id="REQ-1", text="The car shall roll.", level="system", satisfied_by=["Car.Wheel"]),
    ]


def test_an_edge_to_an_unknown_node_is_refused_instead_of_creating_the_node():
    model, _ = assemble("car", _car())
    with pytest.raises(DanglingReferenceError):
        model.relate("Car", "Car.Ghost", RelationKind.TRACE)
    assert "Car.Ghost" not in model.graph


def test_a_duplicate_id_is_refused_with_the_id():
    model = SystemModel("m")
    block = Block(id="A")
    model.add_node("A", "block", block)
    with pytest.raises(DuplicateIdError, match="A"):
        model.add_node("A", "block", block)


def test_parts_ports_values_and_satisfiers_are_queryable():
    model, issues = assemble("car", _car())
    assert issues == []
    assert model.parts("Car") == [("wheel", "Car.Wheel")]
    assert model.ports("Car.Wheel") == ["Car.Wheel.force_in"]
    assert model.values("Car") == ["Car.mass"]
    assert model.satisfied_by("REQ-1") == ["Car.Wheel"]
    assert model.roots() == ["Car"]


def test_element_ids_are_frozen():
    block = Block(id="A")
    with pytest.raises(ValueError):
        block.id = "B"


def test_a_misspelt_field_is_rejected():
    with pytest.raises(ValueError):
        Block(id="A", vaules=[])


def test_asking_for_an_unknown_element_names_it():
    model, _ = assemble("car", _car())
    with pytest.raises(ModelError, match="Car.Nothing"):
        model.element("Car.Nothing")


def test_a_misspelt_path_gets_the_closest_id_as_it_is_written():
    model, _ = assemble("car", _car())
    assert model.resolve("car.wheel.force_in") == "Car.Wheel.force_in"
    with pytest.raises(ModelError, match=r"of that name \(did you mean 'Car.Wheel.force_in'\?\)"):
        model.resolve("car.wheel.forse_in")
    with pytest.raises(ModelError, match=r"of that name$"):
        model.resolve("Truck.Axle")


def test_a_requirement_s_impact_is_its_own_verdict_and_its_parents():
    # a review found 'impact REQ-SYS-001' say that no requirement depends on it, though REQ-STK-001 is its worst
    parent = Requirement(id="REQ-0", text="The car shall be good.", level="stakeholder", satisfied_by=["Car"])
    child = Requirement(id="REQ-2", text="The car shall be light.", level="system", satisfied_by=["Car"],
                        derived_from=["REQ-0"])
    model, issues = assemble("car", [*_car(), parent, child])
    assert issues == []
    assert model.requirements_depending_on("REQ-2") == ["REQ-0", "REQ-2"]
    assert model.requirements_depending_on("REQ-0") == ["REQ-0"]
