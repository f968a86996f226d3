"""Property test: junk in any key of any bundled case is refused cleanly, never a crash (issue 14).

Every key of every bundled case (``cases/*.yaml``) is set in turn to each value of the junk list
of the issue, and every number is scaled by 1e-6 ... 1e6 and has its sign flipped. Loading the
mutated case (what ``riser validate`` does, batch checks included) must either succeed or raise
:class:`CaseError` (exit 2), within a time limit (no hang). A mutated case that loads must also
run its cheap analyses (properties, static) to summary numbers that are not NaN or fail with
:class:`AnalysisError` (exit 2) - never with another exception (exit 3).

The default run takes a small deterministic sample (a few seconds); ``-m slow`` runs them all.
"""

from __future__ import annotations

import copy
import math
import random
import signal
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest
import yaml

from riser_cli.batch.spec import plan_batch
from riser_cli.case import CaseError
from riser_cli.case.batch import BatchSource
from riser_cli.case.loader import LoadedCase, load_case_text
from riser_cli.case.yamlio import load_yaml
from riser_cli.model.errors import AnalysisError
from riser_cli.pipeline import run_loaded
from tests.conftest import BUNDLED

#: The junk values of the issue, as YAML text (so that .nan and 10**12 arrive as written).
JUNK = [
    "-1",
    "0",
    "1e300",
    "-1e-300",
    "1e308",
    "5e-324",
    ".inf",
    "-.inf",
    ".nan",
    '""',
    "abc",
    '"3 furlongs"',
    '"12 kg"',
    "[]",
    "{}",
    "true",
    "null",
    "10**12",
]
#: Factors every number is scaled by, and each with the sign flipped.
SCALES = [1e-6, 1e-3, 1e3, 1e6]
#: Longest a load may take [s] (a hang is far beyond it).
LOAD_SECONDS = 2.0
#: Longest the cheap analyses may take on a mutated case [s].
RUN_SECONDS = 20.0
#: Mutations the default run samples.
SAMPLE = 60

Path_ = tuple  # a YAML path: keys and list indices


def _leaves(data: object, path: Path_ = ()) -> Iterator[tuple[Path_, object]]:
    """Every key and list item of the document, depth first."""
    if isinstance(data, dict):
        for key, value in data.items():
            yield path + (key,), value
            yield from _leaves(value, path + (key,))
    elif isinstance(data, list):
        for index, value in enumerate(data):
            yield path + (index,), value
            yield from _leaves(value, path + (index,))


def _mutations(case: Path) -> list[tuple[str, Path_, str]]:
    """(case file, path, YAML text of the new value) for every key of ``case``."""
    data, _ = load_yaml(case.read_text(encoding="utf-8"), str(case))
    out = []
    for path, value in _leaves(data):
        for junk in JUNK:
            out.append((case.name, path, junk))
        if isinstance(value, int | float) and not isinstance(value, bool):
            for scale in SCALES:
                for sign in (1, -1):
                    out.append((case.name, path, repr(sign * scale * value)))
            out.append((case.name, path, repr(-value)))
    return out


ALL = [m for case in BUNDLED for m in _mutations(case)]
_CASES = {case.name: case for case in BUNDLED}


def _mutated_text(case: Path, path: Path_, value_text: str) -> str:
    data, _ = load_yaml(case.read_text(encoding="utf-8"), str(case))
    target = data
    for part in path[:-1]:
        target = target[part]
    target[path[-1]] = "__MUTATED__"
    analyses = data.get("analyses")
    mc = analyses.get("monte_carlo") if isinstance(analyses, dict) else None
    if isinstance(mc, dict) and path != ("analyses", "monte_carlo", "samples"):
        mc["samples"] = min(mc.get("samples", 64), 64)  # the sample is drawn for every mutation
    text = yaml.safe_dump(data, sort_keys=False, allow_unicode=True)
    return text.replace("__MUTATED__", value_text)


class Hang(Exception):
    """The step took longer than its limit."""


@contextmanager
def _time_limit(seconds: float):
    """Raise :class:`Hang` in this (main) thread after ``seconds`` (a hang must not stall CI)."""
    if not hasattr(signal, "setitimer"):
        yield
        return

    def fire(signum, frame):
        raise Hang(f"more than {seconds} s")

    previous = signal.signal(signal.SIGALRM, fire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def _finite_summary(value: object, where: str = "") -> list[str]:
    """Paths of summary numbers that are NaN (a computation gone wrong).

    An infinity is a legitimate answer of some ratios (the tension ratio of a line with no
    submerged weight) and summary.json writes it, like every number that is not finite, as
    null; a NaN never is.
    """
    if isinstance(value, float) and math.isnan(value):
        return [where]
    if isinstance(value, dict):
        return [w for k, v in value.items() for w in _finite_summary(v, f"{where}.{k}")]
    if isinstance(value, list | tuple):
        return [w for i, v in enumerate(value) for w in _finite_summary(v, f"{where}[{i}]")]
    return []


def _cheap(loaded: LoadedCase) -> list[str]:
    """The analyses of a mutated case cheap enough to run for every mutation."""
    names = list(loaded.case.analyses.names())
    return [n for n in ("properties", "static") if n == "properties" or n in names]


def check(case_name: str, path: Path_, value_text: str, run: bool) -> None:
    """Load the mutation (and run its cheap analyses if ``run``): no crash, no hang, finite."""
    case = _CASES[case_name]
    text = _mutated_text(case, path, value_text)
    where = f"{case_name}: {'.'.join(map(str, path))} = {value_text}"
    start = time.perf_counter()
    try:
        with _time_limit(LOAD_SECONDS * 5):
            loaded = load_case_text(text, str(case))
    except CaseError as exc:
        assert exc.problems, where
        for problem in exc.problems:
            assert problem.text(), where
        return
    except Hang:
        pytest.fail(f"loading hung: {where}")
    except Exception as exc:  # noqa: BLE001 - the property under test
        pytest.fail(f"exit 3 on load: {where}: {type(exc).__name__}: {exc}")
    assert time.perf_counter() - start < LOAD_SECONDS, f"slow load: {where}"
    if not run:
        return
    doc = loaded.resolved
    if "batch" in doc or "monte_carlo" in doc.get("analyses", {}):
        raw, marks = load_yaml(text, str(case))
        source = BatchSource(loaded=loaded, raw=raw, marks=marks, filename=str(case))
        try:
            with _time_limit(LOAD_SECONDS * 5):
                plan_batch(source)  # draws the Monte Carlo sample: every value finite
        except CaseError:
            return
        except Hang:
            pytest.fail(f"planning the batch hung: {where}")
        except Exception as exc:  # noqa: BLE001 - the property under test
            pytest.fail(f"exit 3 on batch planning: {where}: {type(exc).__name__}: {exc}")
    try:
        with _time_limit(RUN_SECONDS):
            results = run_loaded(loaded, _cheap(loaded), summary_only=True)
    except (CaseError, AnalysisError):
        return
    except Hang:
        pytest.fail(f"the analyses hung: {where}")
    except Exception as exc:  # noqa: BLE001 - the property under test
        pytest.fail(f"exit 3 on run: {where}: {type(exc).__name__}: {exc}")
    for output in results.outputs:
        bad = _finite_summary(copy.deepcopy(output.summary), output.name)
        assert not bad, f"NaN in the results {bad[:5]}: {where}"


def _ids(mutations):
    return [f"{c}:{'.'.join(map(str, p))}={v}" for c, p, v in mutations]


_SAMPLED = random.Random(14).sample(ALL, SAMPLE)


@pytest.mark.parametrize("case_name, path, value_text", _SAMPLED, ids=_ids(_SAMPLED))
def test_sampled_mutations_load_cleanly(case_name, path, value_text):
    check(case_name, path, value_text, run=False)


@pytest.mark.slow
@pytest.mark.parametrize("case_name", sorted(_CASES))
def test_every_mutation_loads_cleanly_and_runs_to_finite_results(case_name):
    failures = []
    for name, path, value_text in ALL:
        if name == case_name:
            try:
                check(name, path, value_text, run=True)
            except (AssertionError, pytest.fail.Exception) as exc:
                failures.append(str(exc).splitlines()[0])
    assert not failures, f"{len(failures)} mutations failed:\n" + "\n".join(failures[:40])
