"""Start-up time of the command line: ``riser --help`` and ``riser validate CASE``.

The target of issue 15: both under 0.5 s on a quiet machine. Each command runs in a fresh
Python (a subprocess, as a user starts it), best of ``--repeat`` runs; the wall time and the
CPU time of the child (user + system, less sensitive to other load on the machine) are
printed, and, with ``--modules``, which of the notable libraries each command loaded (never
scipy's submodules, pandas, matplotlib or the solvers: ``tests/unit/test_architecture.py``
checks that; validate needs numpy, jsonschema and pint, and typer loads pydantic to convert
the arguments of any command).

Run: ``python benchmarks/cli_start.py [--repeat 5] [--modules]``.
"""

from __future__ import annotations

import argparse
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGET_S = 0.5
CASE = ROOT / "cases" / "api2j-500-20-1.yaml"
COMMANDS = {
    "riser --help": ["--help"],
    f"riser validate {CASE.relative_to(ROOT)}": ["validate", str(CASE)],
}
#: Libraries worth knowing about at start (a package and its submodules; ``scipy.`` means
#: scipy's submodules: pint imports the bare package, which loads none of them).
NOTABLE = (
    "scipy.",
    "pandas",
    "matplotlib",
    "dask",
    "numpy",
    "pint",
    "jsonschema",
    "pydantic",
    "riser_cli.solvers",
    "riser_cli.pipeline",
    "riser_cli.batch",
)
#: Prints the loaded module names after running the command, in the child.
_PROBE = """
import sys
from riser_cli.cli.app import app
sys.argv = ["riser", *sys.argv[1:]]
try:
    app()
except SystemExit:
    pass
sys.stderr.write("\\n".join(sorted(sys.modules)) + "\\n")
"""


def _child_env() -> dict[str, str]:
    """The environment of the child: this checkout first on the path, no colours."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), env.get("PYTHONPATH")]))
    env.setdefault("NO_COLOR", "1")
    return env


def time_command(args: list[str], repeat: int, module: bool = True) -> tuple[float, float]:
    """Best wall time and best CPU time (user + system) of ``python -m riser_cli ARGS`` (of
    ``python ARGS`` when not ``module``) [s]."""
    walls, cpus = [], []
    for _ in range(repeat):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        subprocess.run(
            [sys.executable, *(["-m", "riser_cli"] if module else []), *args],
            check=True,
            stdout=subprocess.DEVNULL,
            env=_child_env(),
            cwd=ROOT,
        )
        walls.append(time.perf_counter() - start)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return min(walls), min(cpus)


def notable_modules(args: list[str]) -> list[str]:
    """The libraries of :data:`NOTABLE` that ``riser ARGS`` loads."""
    done = subprocess.run(
        [sys.executable, "-c", _PROBE, *args],
        check=True,
        capture_output=True,
        text=True,
        env=_child_env(),
        cwd=ROOT,
    )
    loaded = done.stderr.splitlines()
    return [
        prefix.rstrip(".") for prefix in NOTABLE if any(_under(name, prefix) for name in loaded)
    ]


def _under(name: str, prefix: str) -> bool:
    """``name`` is the package ``prefix`` or one of its modules; for ``scipy.``, one of scipy's
    public sub-packages (not the private modules the bare package loads)."""
    if prefix == "scipy.":
        top, _, rest = name.partition(".")
        return top == "scipy" and bool(rest) and not rest.startswith("_") and rest != "version"
    return name == prefix or name.startswith(prefix + ".")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5, help="runs per command (best kept)")
    parser.add_argument(
        "--modules", action="store_true", help="also list the heavy libraries each one loads"
    )
    options = parser.parse_args()
    print(f"{'command (best of ' + str(options.repeat) + ')':44s} {'wall [s]':>9s} {'CPU [s]':>9s}")
    wall, cpu = time_command(["-c", "pass"], options.repeat, module=False)
    print(f"{'python -c pass (the floor)':44s} {wall:9.3f} {cpu:9.3f}")
    for label, args in COMMANDS.items():
        wall, cpu = time_command(args, options.repeat)
        verdict = "ok" if wall < TARGET_S else f"over the {TARGET_S} s target"
        print(f"{label:44s} {wall:9.3f} {cpu:9.3f}  {verdict}")
        if options.modules:
            print(f"    loads: {', '.join(notable_modules(args)) or '-'}")


if __name__ == "__main__":
    main()
