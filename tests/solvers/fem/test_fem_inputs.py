"""Bad input to the field solver: a ParameterError naming the parameter, before any solve."""

from __future__ import annotations

import math

import numpy as np
import pytest

from mrdamper.errors import ParameterError
from mrdamper.solvers.calibration import thesis_geometry
from mrdamper.solvers.fem import MAX_CURRENT_A, solve_axisymmetric
from mrdamper.solvers.fem.layouts import (
    rectangular_layout,
    solenoid_layout,
    solve_layout,
)
from mrdamper.solvers.fem.materials import TabulatedReluctivity
from mrdamper.solvers.fem.mesh import build_mesh, damper_layout
from mrdamper.solvers.fluid import CarlsonFluid
from mrdamper.solvers.geometry import DamperGeometry
from mrdamper.solvers.magnetic import FrohlichKennellySteel, LinearMaterial

AIR = LinearMaterial(relative_permeability=1.0)


@pytest.fixture(scope="module")
def thesis() -> DamperGeometry:
    return thesis_geometry()


@pytest.mark.parametrize("change, named", [
    ({"gap_m": 0.05e-3}, "gap_m"),  # 0.05 mm: below 1/400 of the outer radius
    ({"core_radius_m": 0.021 - 0.01e-3}, "piston_radius_m"),  # a coil window 0.01 mm thick
    ({"coil_width_m": 0.02e-3}, "coil_width_m"),
])
def test_a_geometry_the_mesher_cannot_build_names_the_dimension(thesis, change, named):
    with pytest.raises(ParameterError, match="too thin for the mesh") as err:
        solve_axisymmetric(thesis.replace(**change), 1.0)
    assert err.value.element == named


@pytest.mark.parametrize("current", [-0.1, MAX_CURRENT_A + 1.0, math.nan, math.inf, "2"])
def test_a_current_outside_its_range_names_current_a(thesis, current):
    with pytest.raises(ParameterError) as err:
        solve_axisymmetric(thesis, current)
    assert err.value.element == "current_a"


def test_other_bad_arguments_name_themselves(thesis):
    for kwargs, named in (({"refinement": 9}, "refinement"), ({"refinement": 1.5}, "refinement"),
                          ({"cells_across_gap": 1}, "cells_across_gap"),
                          ({"far_field_factor": 0.1}, "far_field_factor"),
                          ({"velocity_m_per_s": math.nan}, "velocity_m_per_s")):
        with pytest.raises(ParameterError) as err:
            solve_axisymmetric(thesis, 1.0, **kwargs)
        assert err.value.element == named, kwargs
    with pytest.raises(ParameterError) as err:
        damper_layout("thesis")  # type: ignore[arg-type]
    assert err.value.element == "geometry"


def test_a_layout_with_crossed_breaks_or_a_missing_material_is_refused():
    with pytest.raises(ParameterError) as err:
        solenoid_layout(0.02, 0.01, 0.1, 0.5)  # outer radius inside the inner one
    assert err.value.element == "outer_radius_m"
    layout = solenoid_layout(0.01, 0.012, 0.1, 0.5)
    with pytest.raises(ParameterError) as err:
        solve_layout(layout, {"air": AIR}, {"coil": 1.0})
    assert err.value.element == "coil" and "no material" in str(err.value)
    with pytest.raises(ParameterError) as err:
        solve_layout(layout, {"air": AIR, "coil": AIR}, {"winding": 1.0})
    assert err.value.element == "winding"
    with pytest.raises(ParameterError) as err:
        solve_layout(layout, {"air": AIR, "coil": AIR}, {"coil": 1.0}, open_sides=("axis",))
    assert err.value.element == "open_sides"
    with pytest.raises(ParameterError) as err:
        rectangular_layout((0.0, 1.0), (0.0, 1.0), (("a",),), cells_per_segment=0)
    assert err.value.element == "cells_per_segment"
    with pytest.raises(ParameterError) as err:
        build_mesh(layout, refinement=-1)
    assert err.value.element == "refinement"


def test_points_outside_the_mesh_are_refused():
    solution = solve_layout(solenoid_layout(0.01, 0.012, 0.1, 0.5), {"air": AIR, "coil": AIR}, {"coil": 1.0})
    with pytest.raises(ParameterError):
        solution.flux_density_at(np.array([0.6]), np.array([0.0]))


@pytest.mark.parametrize("material", [FrohlichKennellySteel(), CarlsonFluid()])
def test_the_tabulated_curve_is_the_material_own_curve(material):
    table = TabulatedReluctivity(material)
    b = np.array([1e-6, 1e-3, 0.1, 0.5, 1.0, 1.5, 1.9, 2.1, 3.0, 5.0])
    nu, kappa = table.evaluate(b)
    exact = np.array([material.field_from_flux_density(x) / x for x in b])
    assert nu == pytest.approx(exact, rel=1e-4)
    step = 1e-6 * b
    slope = np.array([(material.field_from_flux_density(x + d) - material.field_from_flux_density(x - d)) / (2 * d)
                      for x, d in zip(b, step, strict=True)])
    assert nu + kappa * b**2 == pytest.approx(slope, rel=2e-3)  # dH/dB, what Newton's Jacobian uses
