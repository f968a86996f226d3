"""The batch plan: what a ``riser batch`` run does, fixed before anything runs.

A plan holds the variants, the analyses each runs, the summary keys kept, and the *definition*:
everything that decides the results (the resolved base case, the analyses, the outputs kept,
every variant's inputs and seed), hashed. The store keeps the definition hash; a rerun with a
different definition is refused instead of mixing two batches in one store. Where the variants
run (workers, scheduler) is not part of the definition, nor is the Monte Carlo
post-processing (responses, limits, fits), which is recomputed from the stored outputs.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Sequence
from dataclasses import dataclass

from riser_cli.batch.variants import (
    SampleDesign,
    SampleError,
    Variant,
    matrix_variants,
    monte_carlo_variants,
    sample_design,
)
from riser_cli.case import CaseError, Problem, resolve
from riser_cli.case.batch import BatchSource, build_batch
from riser_cli.model.batch import BatchSettings, Execution, MonteCarloSettings

#: Version of the definition layout (bump when it changes meaning).
DEFINITION_FORMAT = 1


@dataclass(frozen=True)
class BatchPlan:
    """A batch, ready to run.

    Attributes
    ----------
    kind : str
        ``matrix`` (a ``batch:`` block) or ``monte_carlo``.
    source : BatchSource
        The case file.
    settings : BatchSettings or MonteCarloSettings
    analyses : tuple of str
        Analyses each variant runs (``properties`` first).
    outputs : tuple of str
        Glob patterns of the summary keys kept; empty = all.
    variants : sequence of Variant
        Built lazily for a matrix (:class:`~riser_cli.batch.variants.MatrixVariants`).
    design : SampleDesign or None
        The Monte Carlo sample.
    definition : dict
        What decides the results (see the module docstring), without the variant list.
    definition_hash : str
        SHA-256 of the definition and of every variant.
    base_case_hash : str
        SHA-256 of the resolved base case of the variants.
    """

    kind: str
    source: BatchSource
    settings: BatchSettings | MonteCarloSettings
    analyses: tuple[str, ...]
    outputs: tuple[str, ...]
    variants: Sequence[Variant]
    design: SampleDesign | None
    definition: dict
    definition_hash: str
    base_case_hash: str

    @property
    def execution(self) -> Execution:
        """Workers and scheduler asked for in the case file."""
        return self.settings.execution

    @property
    def keep_results(self) -> bool:
        """Write each variant's full result directory."""
        return self.settings.keep_results


def _canonical(data) -> str:
    return json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False, default=str)


def plan_batch(source: BatchSource) -> BatchPlan:
    """The plan of the batch a case file defines.

    Raises
    ------
    CaseError
        The case has neither a ``batch:`` block nor ``analyses.monte_carlo``.
    """
    doc = source.loaded.resolved
    base = resolve(source.template, source.marks, source.filename)
    mc = source.loaded.case.analyses.get(MonteCarloSettings.name)
    batch = build_batch(doc)
    if mc is None and batch is None:
        raise CaseError(
            [
                Problem(
                    "this case defines no batch",
                    file=source.filename,
                    hint="add a batch: block (matrix or cases) or analyses.monte_carlo",
                )
            ]
        )
    if isinstance(mc, MonteCarloSettings):
        try:
            design = sample_design(mc, doc)
        except SampleError as exc:
            where: tuple[str, ...] = ("analyses", "monte_carlo", "variables", exc.path)
            if exc.key == "expression":
                where += ("expression",)
            raise CaseError(
                [
                    Problem(
                        str(exc),
                        path=where,
                        line=source.marks.line(where),
                        file=source.filename,
                        hint="change the expression or its bounds so that it stays finite "
                        "(log and sqrt of positive numbers, no overflowing powers)",
                    )
                ]
            ) from None
        variants: Sequence[Variant] = monte_carlo_variants(mc, doc, design)
        analyses: tuple[str, ...] = (
            ("properties", mc.analysis) if mc.analysis != "properties" else ("properties",)
        )
        outputs: tuple[str, ...] = (f"analyses.{mc.analysis}.*",)
        settings: BatchSettings | MonteCarloSettings = mc
        block = {k: v for k, v in doc["analyses"]["monte_carlo"].items()}
        described = {
            k: block.get(k)
            for k in ("samples", "seed", "sampler", "analysis", "variables", "wave_seed")
        }
        kind = "monte_carlo"
    else:
        assert batch is not None
        design = None
        variants = matrix_variants(batch, doc)
        listed = batch.analyses or tuple(base.case.analyses.names())
        analyses = tuple(dict.fromkeys(("properties", *listed)))
        outputs = batch.outputs
        settings = batch
        described = {k: v for k, v in doc["batch"].items() if k not in ("workers", "keep_results")}
        kind = "matrix"
    definition = {
        "format": DEFINITION_FORMAT,
        "kind": kind,
        "base_case_sha256": base.case_hash,
        "analyses": list(analyses),
        "outputs": list(outputs),
        "settings": described,
        "variants": len(variants),
    }
    digest = hashlib.sha256(_canonical(definition).encode())
    for v in variants:
        digest.update(_canonical([v.index, v.inputs, v.seed, v.label, v.set_wave_seed]).encode())
    return BatchPlan(
        kind=kind,
        source=source,
        settings=settings,
        analyses=analyses,
        outputs=outputs,
        variants=variants,
        design=design,
        definition=definition,
        definition_hash=digest.hexdigest(),
        base_case_hash=base.case_hash,
    )


def definition_changes(old: dict, new: dict, limit: int = 6) -> list[str]:
    """Human lines saying what differs between two definitions (for the refusal message)."""
    flat_old, flat_new = _flatten(old), _flatten(new)
    lines = []
    for key in sorted(set(flat_old) | set(flat_new)):
        a, b = flat_old.get(key, "(absent)"), flat_new.get(key, "(absent)")
        if a != b:
            lines.append(f"{key}: {_show(a)} -> {_show(b)}")
    if not lines:
        lines.append("the variants' inputs or seeds differ")
    if len(lines) > limit:
        lines = lines[:limit] + [f"... and {len(lines) - limit} more"]
    return lines


def _show(value) -> str:
    text = json.dumps(value, default=str) if not isinstance(value, str) else value
    return text if len(text) <= 60 else text[:57] + "..."


def _flatten(data, prefix: str = "") -> dict:
    out = {}
    if isinstance(data, dict):
        for key, value in data.items():
            out.update(_flatten(value, f"{prefix}.{key}" if prefix else str(key)))
    else:
        out[prefix] = data
    return out
