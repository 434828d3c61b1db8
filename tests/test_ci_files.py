"""The CI files offered to users' projects: parsed, and their mrdamper commands run on the fixture project."""

from __future__ import annotations

import json
import re
import shlex
from pathlib import Path

import yaml

from mrdamper.cli import main

REPO = Path(__file__).parent.parent
GITHUB = REPO / "docs" / "ci" / "github-actions.yml"
GITLAB = REPO / "docs" / "ci" / "gitlab-ci.yml"
HOOKS = REPO / ".pre-commit-hooks.yaml"


def _mrdamper_commands(lines: list[str]) -> list[list[str]]:
    """The ``mrdamper ...`` command lines among shell lines, as argument lists without ``mrdamper``."""
    return [shlex.split(line)[1:] for line in lines if shlex.split(line)[:1] == ["mrdamper"]]


def _passing(springmass: Path) -> Path:
    """The fixture made to pass: the broken analysis and its requirement removed, the sag limit relaxed."""
    reqs = springmass / "requirements" / "reqs.yaml"
    text = reqs.read_text().replace("<= 5 cm", "<= 10 cm")
    reqs.write_text(text[:text.index("  - id: REQ-T-003")])
    (springmass / "analyses" / "cases.yaml").unlink()
    return springmass


def _run_in(project: Path, monkeypatch, commands: list[list[str]]) -> list[int]:
    monkeypatch.chdir(project)
    return [main(args) for args in commands]


def _github_steps() -> list[dict]:
    workflow = yaml.safe_load(GITHUB.read_text())
    triggers = workflow.get("on", workflow.get(True))  # YAML 1.1 reads a bare `on` as true
    assert {"push", "pull_request"} <= set(triggers)
    (job,) = workflow["jobs"].values()
    return job["steps"]


def test_the_github_workflow_installs_mrdamper_verifies_and_publishes_even_on_failure():
    steps = _github_steps()
    runs = [s["run"] for s in steps if "run" in s]
    assert any(re.search(r"pip install .*\$MRDAMPER", r) for r in runs)
    assert "MRDAMPER" in yaml.safe_load(GITHUB.read_text())["env"]
    (verify_args,) = _mrdamper_commands(runs)
    assert verify_args[:1] == ["verify"] and "--baseline" in verify_args
    published = {s["uses"].split("@")[0]: s for s in steps if "uses" in s}
    junit, site = published["mikepenz/action-junit-report"], published["actions/upload-artifact"]
    assert junit["with"]["report_paths"] == "build/verify/junit.xml" and site["with"]["path"] == "build/verify/site/"
    assert all("failure()" in s["if"] for s in (junit, site))


def test_the_github_workflow_gates_a_project_on_its_baseline(springmass: Path, tmp_path: Path, monkeypatch, capsys):
    project = _passing(springmass)
    steps = _github_steps()
    commands = _mrdamper_commands([s["run"] for s in steps if "run" in s])
    assert _run_in(project, monkeypatch, [["verify", "--project", ".", "--out", str(tmp_path / "first"),
                                           "--update-baseline"]]) == [0]
    assert _run_in(project, monkeypatch, commands) == [0]
    published = [s["with"].get("report_paths") or s["with"].get("path") for s in steps if "with" in s and "uses" in s
                 and not s["uses"].startswith("actions/setup-python")]
    assert all((project / path).exists() for path in published)
    assert (project / "build/verify/site/index.html").is_file()
    baseline = project / "reports" / "traceability.json"
    data = json.loads(baseline.read_text())
    next(r for r in data["requirements"] if r["id"] == "REQ-T-001")["margin"] += 1.0
    baseline.write_text(json.dumps(data))
    capsys.readouterr()
    assert _run_in(project, monkeypatch, commands) == [1]
    assert "regression: REQ-T-001: margin" in capsys.readouterr().out


def test_the_gitlab_job_runs_the_same_gate_and_keeps_its_reports(springmass: Path, tmp_path: Path, monkeypatch):
    (job,) = yaml.safe_load(GITLAB.read_text()).values()
    assert any("$MRDAMPER" in line for line in job["script"]) and "MRDAMPER" in job["variables"]
    artifacts = job["artifacts"]
    assert artifacts["when"] == "always"
    project = _passing(springmass)
    assert _run_in(project, monkeypatch, [["verify", "--project", ".", "--out", str(tmp_path / "first"),
                                           "--update-baseline"]]) == [0]
    assert _run_in(project, monkeypatch, _mrdamper_commands(job["script"])) == [0]
    assert (project / artifacts["reports"]["junit"]).is_file()
    assert all((project / path / "index.html").is_file() for path in artifacts["paths"])


def test_the_pre_commit_hook_checks_the_project_and_rejects_bad_input(springmass: Path, monkeypatch, capsys):
    (hook,) = yaml.safe_load(HOOKS.read_text())
    assert hook["id"] == "mrdamper-check" and hook["language"] == "python" and hook["pass_filenames"] is False
    files = re.compile(hook["files"])
    assert (files.search("requirements/reqs.yaml") and files.search("model/__init__.py")
            and not files.search("README.md"))
    (command,) = _mrdamper_commands([hook["entry"]])
    assert command[0] == "check"
    assert _run_in(springmass, monkeypatch, [command]) == [0]
    reqs = springmass / "requirements" / "reqs.yaml"
    reqs.write_text(reqs.read_text().replace(">= 1.5 Hz", ">= 1.5 furlongz"))
    capsys.readouterr()
    assert _run_in(springmass, monkeypatch, [command]) == [2]
    assert "unknown unit" in capsys.readouterr().err

