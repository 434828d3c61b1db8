import json

import pytest

from mrdamper.cli import main
from mrdamper.solvers import optimization, valve
from mrdamper.solvers.calibration import calibrated_fluid, thesis_geometry

KEYS = {"spring", "force_range_N", "piston_velocity_m_per_s", "geometry_mm", "magnetic",
        "force_N", "dynamic_range", "calibration", "saturation"}


def run(capsys, *argv):
    code = main(["design", *argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_design_json_has_the_keys_of_the_issue_and_the_solver_numbers_of_the_default_optimized_design(capsys):
    code, out, _ = run(capsys, "--json")
    assert code == 0
    doc = json.loads(out)
    assert set(doc) == KEYS
    assert set(doc["spring"]) == {"stiffness_N_per_m", "max_force_N"}
    assert set(doc["magnetic"]) == {"turns", "reluctance_A_per_Wb", "flux_Wb", "gap_flux_density_T",
                                    "steel_max_flux_density_T", "saturated_links"}
    assert set(doc["force_N"]) == {"at_0A", "at_max_current"}
    geometry = optimization.optimized_geometry()
    off, on = (valve.damper_force(geometry, i, 0.5, fluid=calibrated_fluid()) for i in (0.0, 2.0))
    assert doc["force_N"]["at_0A"] == pytest.approx(off.total_n, rel=1e-12)
    assert doc["force_N"]["at_max_current"] == pytest.approx(on.total_n, rel=1e-12)
    assert doc["magnetic"]["flux_Wb"] == pytest.approx(on.magnetic.flux_wb, rel=1e-12)
    assert doc["dynamic_range"] == pytest.approx(on.total_n / off.total_n, rel=1e-12)
    nonlinear = valve.damper_force(geometry, 2.0, 0.5, magnetic_model="nonlinear", fluid=calibrated_fluid())
    assert doc["saturation"]["nonlinear_force_at_max_current_N"] == pytest.approx(nonlinear.total_n, rel=1e-12)


def test_the_thesis_geometry_meets_its_calibration_target_of_1_3039_t(capsys):
    code, out, _ = run(capsys, "--geometry", "thesis", "--json")
    doc = json.loads(out)
    assert code == 0 and doc["magnetic"]["gap_flux_density_T"] == pytest.approx(1.3039)  # fitted, not predicted
    assert doc["magnetic"]["saturated_links"]  # the linear circuit needs about 10 T in the core


def test_zero_velocity_gives_a_null_dynamic_range_not_infinity(capsys):
    code, out, _ = run(capsys, "--velocity", "0", "--json")
    assert code == 0 and json.loads(out)["dynamic_range"] is None


def test_geometry_file_with_a_misspelt_key_fails_naming_file_and_line(capsys, tmp_path):
    path = tmp_path / "geo.yaml"
    path.write_text("gap: 1.2 mm\npistn_radius: 20 mm\n")
    code, _, err = run(capsys, "--geometry", str(path))
    assert code == 2
    assert f"{path}:2" in err and "pistn_radius" in err


def test_geometry_file_with_a_wrong_unit_fails_naming_the_line(capsys, tmp_path):
    path = tmp_path / "geo.yaml"
    path.write_text("gap: 1.2 kg\n")
    code, _, err = run(capsys, "--geometry", str(path))
    assert code == 2
    assert f"{path}:1" in err


def test_geometry_file_changes_the_force(capsys, tmp_path):
    path = tmp_path / "geo.yaml"
    path.write_text("gap: 1.1 mm\n")  # the thesis geometry otherwise (829.1 N at 1.3 mm)
    code, out, _ = run(capsys, "--geometry", str(path), "--json")
    assert code == 0
    doc = json.loads(out)
    assert doc["geometry_mm"]["gap_mm"] == pytest.approx(1.1)
    assert doc["force_N"]["at_0A"] > 829.2


def test_plot_writes_the_three_figures(capsys, tmp_path):
    code, _, _ = run(capsys, "--plot", str(tmp_path))
    assert code == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["fig4_2_sensitivity_0A.png", "fig4_3_sensitivity_2A.png", "fig4_4_force_current.png"]


def test_optimize_reports_a_feasible_optimum_and_the_thesis_margins(capsys):
    code, out, _ = run(capsys, "--optimize", "--json")
    assert code == 0
    doc = json.loads(out)
    assert doc["thesis_geometry"]["margins"]["off_state_force_N"] == pytest.approx(3.1039, abs=1e-3)
    assert doc["seconds"] < 10
    report = doc["optimum_report"]
    assert report["off_state_force_N"] >= 826
    assert report["nonlinear"]["on_state_force_N"] >= 2150
    assert doc["optimum"]["feasible"] and report["feasible"]
    assert report["nonlinear"]["steel_max_flux_density_T"] <= 1.5
    assert doc["thesis_box_bound"]["infeasible"]
    assert not doc["thesis_geometry_saturation_aware"]["feasible"]


def test_optimized_geometry_reports_the_saturation_aware_design(capsys):
    from mrdamper.solvers.optimization import optimized_geometry

    code, out, _ = run(capsys, "--geometry", "optimized", "--json")
    assert code == 0
    doc = json.loads(out)
    assert doc["geometry_mm"]["piston_radius_mm"] == pytest.approx(optimized_geometry().piston_radius_m * 1e3)
    assert doc["saturation"]["meets_saturation_aware_constraints"]
    assert doc["saturation"]["nonlinear_saturated_links"] == []
    assert doc["saturation"]["nonlinear_force_at_max_current_N"] >= 2150


def test_sensitivity_ranks_the_gap_first_one_at_a_time(capsys):
    code, out, _ = run(capsys, "--sensitivity", "--json")
    assert code == 0
    doc = json.loads(out)
    assert doc["one_at_a_time"]["2A"][0]["variable"] == "gap_m"


def test_magnetics_fem_adds_the_field_solution_beside_the_reluctance_results(capsys):
    from mrdamper.solvers.fem import solve_axisymmetric

    code, out, _ = run(capsys, "--geometry", "thesis", "--magnetics", "fem", "--current", "1", "--json")
    assert code == 0
    doc = json.loads(out)
    assert set(doc) == KEYS | {"fem"}
    block = doc["fem"]
    assert {"gap_flux_density_T", "steel_max_T", "leakage_fraction", "force_on_N", "mesh", "convergence"} <= set(block)
    assert set(block["mesh"]) == {"elements", "dofs"}
    expected = solve_axisymmetric(thesis_geometry(), 1.0, check_convergence=False)
    assert block["gap_flux_density_T"] == pytest.approx(expected.gap_flux_density_t, rel=1e-9)
    assert block["force_on_N"] == pytest.approx(expected.force_on_n, rel=1e-9)
    assert block["steel_max_T"] == pytest.approx(expected.steel_max_t, rel=1e-9)
    assert block["mesh"] == {"elements": expected.elements, "dofs": expected.dofs}
    assert 0.0 < block["convergence"]["relative_change_on_refinement"] < 0.02
    # the field solution leaks and saturates: well below the linear network's 0.65 T at 1 A
    assert (block["gap_flux_density_T"] < doc["saturation"]["nonlinear_gap_flux_density_T"] * 1.2
            < doc["magnetic"]["gap_flux_density_T"])


def test_magnetics_fem_text_output_shows_the_fem_block(capsys):
    code, out, _ = run(capsys, "--geometry", "thesis", "--magnetics", "fem", "--current", "0.5")
    assert code == 0
    fem_part = out[out.index("\nfem:"):]
    for key in ("gap_flux_density_T", "steel_max_T", "leakage_fraction", "force_on_N", "elements", "dofs",
                "relative_change_on_refinement"):
        assert f"{key}:" in fem_part


def test_magnetics_fem_on_a_geometry_the_mesher_cannot_build_exits_2_naming_it(capsys, tmp_path):
    path = tmp_path / "geo.yaml"
    path.write_text("gap: 0.05 mm\n")
    code, _, err = run(capsys, "--geometry", str(path), "--magnetics", "fem")
    assert code == 2
    assert err.splitlines()[0].startswith("error: gap_m: ") and "too thin for the mesh" in err


def test_an_unknown_magnetics_model_is_a_usage_error(capsys):
    code, _, err = run(capsys, "--magnetics", "femm")
    assert code == 2 and "--magnetics" in err


def test_magnetics_fem_plot_adds_the_field_plot(capsys, tmp_path):
    code, _, _ = run(capsys, "--geometry", "thesis", "--magnetics", "fem", "--plot", str(tmp_path), "--json")
    assert code == 0
    field = tmp_path / "fem_field.png"
    assert field.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fem_field.png", "fig4_2_sensitivity_0A.png",
                                                          "fig4_3_sensitivity_2A.png", "fig4_4_force_current.png"]


def test_an_impossible_geometry_value_names_its_key_and_line(capsys, tmp_path):
    # a review found 'geo.yaml: gap_m: must be positive' with no line, where an unknown key had one
    path = tmp_path / "geo.yaml"
    path.write_text("piston_radius: 20 mm\ngap: 0 mm\n")
    code, _, err = run(capsys, "--geometry", str(path))
    assert code == 2 and err == f"error: {path}:2: gap: must be positive, got 0.0\n"
