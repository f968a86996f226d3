"""The provenance line every output carries: tool version and resolved-case hash."""

from __future__ import annotations

import unicodedata

from riser_cli.model.results import CaseResults


def one_line(text: str) -> str:
    """``text`` with its control characters and line separators escaped (``\\n``, ``\\x1b``,
    ``\\u2028``), so that it stays on one line of a comment or a heading: a name with a
    newline cannot end the ``#`` comment of a CSV file and forge its header."""
    out = []
    for ch in str(text):
        if unicodedata.category(ch) in ("Cc", "Zl", "Zp"):
            escaped = ch.encode("unicode_escape").decode("ascii")
            out.append(escaped if escaped != ch else f"\\x{ord(ch):02x}")
        else:
            out.append(ch)
    return "".join(out)


def provenance_line(results: CaseResults) -> str:
    """``riser_cli 0.1.0 | case sha256 <hash> | <name> | <time>`` on one line."""
    return one_line(
        f"riser_cli {results.version} | case sha256 {results.case_hash} | "
        f"{results.case_name} | {results.created}"
    )
