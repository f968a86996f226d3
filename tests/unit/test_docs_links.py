"""The project's docs stand alone: every link and path they give exists in the repository.

A user who clones the repository gets README.md, DEVELOPERS.md, docs/ and the case schema and
nothing else, so:

- every relative Markdown link ``[text](path)`` or ``[text](path#anchor)`` in README.md,
  DEVELOPERS.md and docs/**/*.md names a file or folder of the repository, and an anchor into
  a Markdown file names one of its headings (GitHub's heading slugs);
- every repository path that a `description` of the case schema mentions (``docs/...``,
  ``cases/...``) exists;
- no doc, schema description, package docstring, bundled case or benchmark refers to a folder
  outside the repository (``shared/``) or to an absolute path of a machine.

These are properties of the files alone (no output of the code is compared), so the tests are
exact; they take well under a second.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT

DOCS = sorted([ROOT / "README.md", ROOT / "DEVELOPERS.md", *(ROOT / "docs").rglob("*.md")])
SCHEMAS = [
    ROOT / "riser_cli" / "schemas" / "case.schema.json",
    ROOT / "schemas" / "case.schema.json",
]

#: Top-level entries of the repository that a path in a description or a doc may start with.
REPO_DIRS = ("docs", "riser_cli", "cases", "schemas", "tests", "benchmarks")

_FENCE = re.compile(r"^(```|~~~).*?^\1[^\n]*$", re.MULTILINE | re.DOTALL)
_INLINE_CODE = re.compile(r"`[^`\n]*`")
# [text](target) and ![alt](target); the text may hold brackets of inline code, not nested links
_LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
_HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$", re.MULTILINE)
_EXTERNAL = re.compile(r"^[a-zA-Z][a-zA-Z0-9+.-]*:")  # http:, https:, mailto:, tcp: ...
#: Absolute paths of a machine: Unix home, work and temporary folders, Windows drives.
_ABSOLUTE = re.compile(
    r"(?<![\w.~/-])(?:/work|/home|/tmp|/root|/Users|/mnt|/opt)/|\b[A-Za-z]:\\\\?\w"
)
#: References to the development workplace's shared folder, outside the repository.
_SHARED = re.compile(r"(?<![\w-])(?:\.\./)*shared/")


def _prose(text: str) -> str:
    """Markdown without fenced code blocks and inline code (links there are not rendered)."""
    return _INLINE_CODE.sub("", _FENCE.sub("", text))


def github_slug(heading: str) -> str:
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens.

    Markdown emphasis and code marks are punctuation too; links keep their text.
    """
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading).strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


def anchors(path: Path) -> set[str]:
    """The heading anchors of a Markdown file, duplicates numbered as GitHub does."""
    seen: dict[str, int] = {}
    result = set()
    for match in _HEADING.finditer(_FENCE.sub("", path.read_text(encoding="utf-8"))):
        slug = github_slug(match.group(2))
        count = seen.get(slug, 0)
        seen[slug] = count + 1
        result.add(slug if count == 0 else f"{slug}-{count}")
    return result


def links(path: Path) -> list[str]:
    """Targets of the Markdown links in a file (code excluded)."""
    return _LINK.findall(_prose(path.read_text(encoding="utf-8")))


def _relative(path: Path) -> str:
    return path.relative_to(ROOT).as_posix()


def link_problems(path: Path) -> list[str]:
    """Broken relative links of one Markdown file, as readable messages."""
    problems = []
    for target in links(path):
        if _EXTERNAL.match(target):
            continue
        file_part, _, anchor = target.partition("#")
        resolved = (path.parent / file_part).resolve() if file_part else path
        where = f"{_relative(path)}: ({target})"
        root = ROOT.resolve()
        if resolved != root and root not in resolved.parents:
            problems.append(f"{where} points outside the repository")
        elif not resolved.exists():
            problems.append(f"{where}: no such file")
        elif anchor and resolved.suffix == ".md" and anchor not in anchors(resolved):
            problems.append(f"{where}: no heading with the anchor #{anchor}")
    return problems


def descriptions(node) -> list[str]:
    """Every `description` string of a JSON Schema, depth first."""
    found = []
    if isinstance(node, dict):
        for key, value in node.items():
            if key == "description" and isinstance(value, str):
                found.append(value)
            else:
                found.extend(descriptions(value))
    elif isinstance(node, list):
        for value in node:
            found.extend(descriptions(value))
    return found


_REPO_PATH = re.compile(r"(?<![\w./<-])((?:\.\./)*(?:" + "|".join(REPO_DIRS) + r")/[^\s`'\"(),;]*)")


def repo_paths(text: str) -> list[str]:
    """Paths into the repository that a text mentions (``docs/case-format.md``); templates
    (``tests/cases/kirk1979-table2-*.yaml``, ``<case>``) and anchors are left out."""
    text = re.sub(r"\b[a-zA-Z][a-zA-Z0-9+.-]*://\S+", "", text)  # URLs
    paths = []
    for token in _REPO_PATH.findall(text):
        token = token.split("#")[0].split(":")[0].rstrip(".")
        if not any(c in token for c in "<>*{}[]"):
            paths.append(token)
    return paths


def test_github_slug_examples():
    """The slug rule on GitHub's documented behaviour: lower case, punctuation (dots, colons,
    parentheses, backticks, dashes of other kinds) removed, spaces (each one) to hyphens."""
    assert github_slug("3.1 Wave spectra") == "31-wave-spectra"
    assert github_slug("Fatigue (`fatigue:`) — `sn_curves.py`") == "fatigue-fatigue--sn_curvespy"
    assert github_slug("`riser.top`, `riser.bottom`") == "risertop-riserbottom"
    assert github_slug("Wave records (OTC 5531 eqs 12-13)") == "wave-records-otc-5531-eqs-12-13"


def test_link_checker_finds_a_broken_link(tmp_path, monkeypatch):
    """The checker itself: a missing file and a missing anchor are reported, good links are
    not, and links inside code are ignored."""
    monkeypatch.setattr(sys.modules[__name__], "ROOT", tmp_path)
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "a.md").write_text("# Title\n\n## Some section\n")
    page = tmp_path / "docs" / "b.md"
    page.write_text(
        "[ok](a.md) [ok](a.md#some-section) [ok](#own) [web](https://example.org/x.md)\n"
        "[missing](c.md) [bad anchor](a.md#nowhere) `[in code](d.md)`\n"
        "```\n[in a block](e.md)\n```\n# Own\n"
    )
    problems = link_problems(page)
    assert len(problems) == 2, problems
    assert "(c.md): no such file" in problems[0] and "#nowhere" in problems[1]


@pytest.mark.parametrize("path", DOCS, ids=_relative)
def test_relative_links_resolve(path):
    """Every relative link of README.md, DEVELOPERS.md and docs/ names an existing file, and
    an anchor into a Markdown file names one of its headings."""
    assert link_problems(path) == []


@pytest.mark.parametrize("path", DOCS, ids=_relative)
def test_paths_in_docs_exist(path):
    """Repository paths the docs name in the text or in code spans (`docs/static.md`,
    `riser_cli/batch/limits.py`) exist; templates with <...> or * are skipped."""
    text = path.read_text(encoding="utf-8")
    spans = " ".join(_INLINE_CODE.findall(text))
    missing = [p for p in repo_paths(spans) if not (ROOT / p).exists()]
    assert missing == [], f"{_relative(path)} names paths that do not exist: {missing}"


def test_schema_copies_are_identical():
    """schemas/case.schema.json is the package's schema (a link or an identical copy)."""
    assert SCHEMAS[0].read_bytes() == SCHEMAS[1].read_bytes()


@pytest.mark.parametrize("schema", SCHEMAS, ids=_relative)
def test_schema_description_paths_exist(schema):
    """Every repository path in a schema description exists (relative to the repository);
    the schema does mention some, so the test is not vacuous."""
    texts = descriptions(json.loads(schema.read_text(encoding="utf-8")))
    mentioned = {p for text in texts for p in repo_paths(text)}
    assert "docs/case-format.md" in mentioned
    missing = sorted(p for p in mentioned if not (ROOT / p).exists())
    assert missing == [], f"schema descriptions name paths that do not exist: {missing}"


def _offending(text: str) -> list[str]:
    """Lines of a text that name shared/ or an absolute path."""
    if not (_ABSOLUTE.search(text) or _SHARED.search(text)):
        return []
    return [
        line.strip() for line in text.splitlines() if _ABSOLUTE.search(line) or _SHARED.search(line)
    ]


@pytest.mark.parametrize("path", DOCS, ids=_relative)
def test_docs_name_no_outside_or_absolute_path(path):
    """No doc refers to the development workplace (shared/) or to an absolute path."""
    assert _offending(path.read_text(encoding="utf-8")) == []


@pytest.mark.parametrize("schema", SCHEMAS, ids=_relative)
def test_schema_names_no_outside_or_absolute_path(schema):
    texts = descriptions(json.loads(schema.read_text(encoding="utf-8")))
    assert [t for t in texts if _offending(t)] == []


SOURCES = sorted(
    [
        *(ROOT / "riser_cli").rglob("*.py"),
        *(ROOT / "cases").glob("*.yaml"),
        *(ROOT / "cases").glob("*.py"),
        *(ROOT / "benchmarks").glob("*.py"),
        *(p for p in (ROOT / "tests").rglob("*.py") if p.name != Path(__file__).name),
        *(ROOT / "tests").rglob("*.yaml"),
    ]
)


def test_sources_cite_no_outside_or_absolute_path():
    """Docstrings and comments of the package, the bundled cases, the benchmarks and the tests
    cite the project's docs (docs/standards.md, docs/case-format.md), not shared/ or a
    machine's absolute path."""
    offending = {
        _relative(p): found for p in SOURCES if (found := _offending(p.read_text(encoding="utf-8")))
    }
    assert offending == {}


def test_checks_is_covered():
    """The scan covers the files the issue named (a guard against an empty glob)."""
    names = {_relative(p) for p in SOURCES}
    assert {"riser_cli/model/criteria.py", "riser_cli/checks/sn_curves.py"} <= names
    assert {"docs/case-format.md", "docs/standards.md", "docs/results.md"} <= {
        _relative(p) for p in DOCS
    }
