"""``riser schema``: print the JSON Schema of a case."""

from __future__ import annotations

import json

from riser_cli.cli.common import EXIT_OK, guarded


def command() -> None:
    """Print the JSON Schema (2020-12) of a case file."""

    def action() -> int:
        from riser_cli.case.schema import case_schema

        print(json.dumps(case_schema(), indent=2))
        return EXIT_OK

    guarded(action)
