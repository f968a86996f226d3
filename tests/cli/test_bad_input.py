"""Bad input gets a clear error and nothing else (issue 2).

For each mistake: ``riser run`` and ``riser validate`` exit 2, print one short line per problem
naming the file, the line and the YAML path, print no traceback and write no result files.
"""

from __future__ import annotations

import re
import tracemalloc

import pytest
from typer.testing import CliRunner

from riser_cli.case import CaseError, load_case
from riser_cli.cli.app import app

runner = CliRunner()


def _both_commands(path, tmp_path):
    out_dir = tmp_path / "results"
    results = []
    for args in (["run", str(path), "--out", str(out_dir)], ["validate", str(path)]):
        result = runner.invoke(app, args)
        results.append(result)
        assert result.exit_code == 2, (args, result.output)
        assert "Traceback" not in result.output
        assert not out_dir.exists(), "no result files may be written for bad input"
    return results[0].stderr


def _assert_line(stderr: str, path_text: str, pattern: str, line: int | None = None):
    lines = [l for l in stderr.splitlines() if l.startswith("error:")]
    hits = [l for l in lines if path_text in l and re.search(pattern, l)]
    assert hits, f"no error line with {path_text!r} and /{pattern}/ in:\n{stderr}"
    if line is not None:
        assert any(f":{line}: " in l for l in hits), f"line {line} not named in {hits}"


def test_missing_required_key(minimal, write_case, tmp_path):
    del minimal["riser"]["sections"][0]["outer_diameter"]
    stderr = _both_commands(write_case(minimal), tmp_path)
    _assert_line(stderr, "riser.sections[0]", "missing required key 'outer_diameter'")


def test_unknown_key_with_did_you_mean(write_case, tmp_path):
    text = """name: x
environment:
  water_depth: 100
riser:
  top_tension: 5.0e5
  sections:
    - length: 100
      outer_diamter: 0.5
      outer_diameter: 0.5
      inner_diameter: 0.45
"""
    stderr = _both_commands(write_case(text), tmp_path)
    _assert_line(
        stderr,
        "riser.sections[0].outer_diamter",
        "unknown key.*did you mean 'outer_diameter'",
        line=8,
    )


def test_wrong_type(minimal, write_case, tmp_path):
    minimal["riser"]["sections"][0]["length"] = [100]
    stderr = _both_commands(write_case(minimal), tmp_path)
    _assert_line(stderr, "riser.sections[0].length", "expected a length")


@pytest.mark.parametrize(
    "path, value",
    [
        (("riser", "sections", 0, "length"), 0.0),
        (("riser", "sections", 0, "outer_diameter"), -0.5),
        (("environment", "water_density"), -1025.0),
        (("riser", "sections", 0, "length"), "-5 ft"),
    ],
)
def test_non_positive_values(minimal, write_case, tmp_path, path, value):
    target = minimal
    for part in path[:-1]:
        target = target[part]
    target[path[-1]] = value
    stderr = _both_commands(write_case(minimal), tmp_path)
    dotted = ".".join(str(p) for p in path).replace(".0.", "[0].")
    _assert_line(stderr, dotted, "must be >")


def test_inner_not_smaller_than_outer(minimal, write_case, tmp_path):
    minimal["riser"]["sections"][0]["inner_diameter"] = 0.5
    stderr = _both_commands(write_case(minimal), tmp_path)
    _assert_line(stderr, "riser.sections[0].inner_diameter", "not smaller than the outer diameter")


def test_unit_of_wrong_dimension(minimal, write_case, tmp_path):
    minimal["riser"]["sections"][0]["length"] = "5 kg"
    stderr = _both_commands(write_case(minimal), tmp_path)
    _assert_line(stderr, "riser.sections[0].length", "'5 kg' is a mass, but a length")


def test_unknown_unit(minimal, write_case, tmp_path):
    minimal["environment"]["water_depth"] = "100 fathomz"
    stderr = _both_commands(write_case(minimal), tmp_path)
    _assert_line(stderr, "environment.water_depth", "unknown unit 'fathomz'")


def test_malformed_yaml(write_case, tmp_path):
    stderr = _both_commands(
        write_case("name: x\nenvironment: {water_depth: 100\nriser: [\n"), tmp_path
    )
    assert "malformed YAML" in stderr


def test_empty_file(write_case, tmp_path):
    stderr = _both_commands(write_case(""), tmp_path)
    assert "the file is empty" in stderr


def test_not_a_mapping(write_case, tmp_path):
    stderr = _both_commands(write_case("- 1\n- 2\n"), tmp_path)
    assert "a case file is a mapping of keys" in stderr


def test_python_object_tag(write_case, tmp_path):
    text = "name: !!python/object/apply:os.system ['echo hacked']\nenvironment: {water_depth: 1}\n"
    stderr = _both_commands(write_case(text), tmp_path)
    _assert_line(stderr, "(top level)", "YAML tag not allowed", line=1)
    assert "hacked" not in stderr


def test_unknown_analysis(minimal, write_case, tmp_path):
    minimal["analyses"] = {"natural_frequncy_typo": {}}
    stderr = _both_commands(write_case(minimal), tmp_path)
    _assert_line(stderr, "analyses.natural_frequncy_typo", "unknown key")


def test_unknown_analysis_in_only(minimal, write_case, tmp_path):
    path = write_case(minimal)
    result = runner.invoke(
        app, ["run", str(path), "--only", "warp_drive", "--out", str(tmp_path / "r")]
    )
    assert result.exit_code == 2
    assert "unknown analysis 'warp_drive'" in result.stderr
    assert not (tmp_path / "r").exists()


def test_lengths_do_not_span(minimal, write_case, tmp_path):
    minimal["riser"]["sections"][0]["length"] = 90.0
    stderr = _both_commands(write_case(minimal), tmp_path)
    _assert_line(stderr, "riser.sections", "add up to 90 m, but the riser spans 100 m")


def test_top_tension_below_weight(minimal, write_case, tmp_path):
    minimal["riser"]["top_tension"] = 10.0e3
    stderr = _both_commands(write_case(minimal), tmp_path)
    _assert_line(
        stderr, "riser.top_tension", r"the riser would be in compression at s = \d+\.\d\d m"
    )


def test_nonexistent_path(tmp_path):
    stderr = _both_commands(tmp_path / "no-such-case.yaml", tmp_path)
    assert "no-such-case.yaml: (top level): no such file" in stderr


def test_absurd_element_count_refused(minimal, write_case, tmp_path):
    minimal["analyses"] = {"properties": {"elements": 10**9}}
    stderr = _both_commands(write_case(minimal), tmp_path)
    _assert_line(stderr, "analyses.properties.elements", "must be <= 100000")


def test_absurd_element_length_refused_before_allocation(minimal, write_case, tmp_path):
    minimal["environment"]["water_depth"] = 1000.0
    minimal["riser"]["sections"][0]["length"] = 1000.0
    minimal["riser"]["top_tension"] = 5e6
    minimal["analyses"] = {"properties": {"element_length": 1e-3}}  # 1e6 elements
    path = write_case(minimal)
    tracemalloc.start()
    with pytest.raises(CaseError) as info:
        load_case(path)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 50e6, f"loading allocated {peak / 1e6:.0f} MB before refusing"
    assert "1,000,000 elements" in str(info.value)
    stderr = _both_commands(path, tmp_path)
    _assert_line(stderr, "analyses.properties.element_length", "more than the limit")


def test_every_problem_reported_not_only_the_first(minimal, write_case, tmp_path):
    minimal["riser"]["sections"][0]["length"] = "5 kg"
    minimal["riser"]["sections"][0]["outer_diameter"] = -1
    minimal["environment"]["water_density"] = "1 lb"
    minimal["vessel"] = {"ofset": 3}
    stderr = _both_commands(write_case(minimal), tmp_path)
    errors = [l for l in stderr.splitlines() if l.startswith("error:")]
    assert len(errors) == 4, stderr


def test_duplicate_key(write_case, tmp_path):
    text = "name: a\nname: b\nenvironment: {water_depth: 1}\n"
    stderr = _both_commands(write_case(text), tmp_path)
    _assert_line(stderr, "name", "appears twice", line=2)


def test_one_bad_case_stops_all(minimal, write_case, tmp_path):
    good = write_case(minimal, "good.yaml")
    minimal["riser"]["sections"][0]["length"] = "x"
    bad = write_case(minimal, "bad.yaml")
    result = runner.invoke(app, ["run", str(good), str(bad), "--out", str(tmp_path / "r")])
    assert result.exit_code == 2
    assert not (tmp_path / "r").exists()


def test_absurd_step_count_refused(minimal, write_case, tmp_path):
    """A duration / time step ratio beyond 1e7 steps (a typo in a unit) is refused at load time,
    naming the duration's line, instead of running for days."""
    minimal["analyses"] = {"time_domain": {"duration": 1e6, "time_step": 1e-5}}
    stderr = _both_commands(write_case(minimal), tmp_path)
    _assert_line(stderr, "analyses.time_domain.duration", r"1e\+11 steps, more than 1e\+07")


def test_internal_errors_exit_3_and_show_a_traceback_only_with_debug(
    minimal, write_case, monkeypatch
):
    """A bug (not a user mistake) exits 3 with one line that asks for --debug; with --debug the
    traceback is printed."""
    import riser_cli.cli.validate as validate

    def broken(path):
        raise RuntimeError("simulated bug")

    monkeypatch.setattr(validate, "load_case", broken)
    path = write_case(minimal)
    plain = runner.invoke(app, ["validate", str(path)])
    assert plain.exit_code == 3
    assert "internal error: RuntimeError: simulated bug" in plain.stderr
    assert "--debug" in plain.stderr and "Traceback" not in plain.output
    debug = runner.invoke(app, ["--debug", "validate", str(path)])
    assert debug.exit_code == 3
    assert "Traceback" in debug.stderr and "simulated bug" in debug.stderr
