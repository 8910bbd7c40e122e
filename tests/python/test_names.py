"""One name for each built-in scenario and study: the one `labrador list`
gives, in the CLI and in Python alike; the former Python name (the path,
"library/…") still runs, with a FutureWarning saying the name."""

import subprocess
import warnings

import pytest

import labrador


def listed(cli, heading):
    """The names `labrador list` gives under the group whose heading starts with `heading`."""
    out = subprocess.run([cli, "list"], check=True, capture_output=True, text=True).stdout
    names, inside = [], False
    for line in out.splitlines():
        if not line.startswith(" "):
            inside = line.startswith(heading)
        elif inside:
            names.append(line.split()[0])
    return names


def test_library_names_are_those_labrador_list_gives(cli):
    runnable = listed(cli, "Scenarios") + listed(cli, "Validation") + listed(cli, "Benchmark")
    assert sorted(labrador.library()) == sorted(runnable)
    assert "class158-leaf-patch" in labrador.library()


def test_the_cli_name_runs_in_python(cli, tmp_path):
    result = labrador.run("class158-leaf-patch")
    assert result.source == "scenarios/library/class158-leaf-patch.toml (built in)"
    subprocess.run([cli, "run", "-q", "class158-leaf-patch", "-o", str(tmp_path / "out")], check=True)


def test_the_former_name_runs_with_a_pointer_to_the_name(cli, tmp_path):
    with pytest.warns(FutureWarning, match="'library/class158-leaf-patch' is now called 'class158-leaf-patch'"):
        old = labrador.run("library/class158-leaf-patch")
    assert old.summary == labrador.run("class158-leaf-patch").summary
    cli_run = subprocess.run([cli, "run", "-q", "library/class158-leaf-patch", "-o", str(tmp_path / "out")],
                             capture_output=True, text=True)
    assert cli_run.returncode == 0, cli_run.stderr
    assert "is now called 'class158-leaf-patch'" in cli_run.stderr


def test_a_misspelt_name_is_answered_as_a_name():
    with pytest.raises(labrador.ScenarioError, match="did you mean 'class158-leaf-patch'"):
        labrador.load("class158-leaf-pach")


def test_a_study_takes_the_name_labrador_list_gives(cli):
    assert "studies/autumn-monte-carlo" in listed(cli, "Studies")
    with warnings.catch_warnings():
        warnings.simplefilter("error", FutureWarning)
        result = labrador.study("studies/autumn-monte-carlo", samples=4)
    assert len(result.runs) == 4
