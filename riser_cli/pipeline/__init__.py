"""The run of a case: solve and assess every analysis (:func:`assess_loaded`), lay it out
(:func:`present_assessment`), write its results; the public API (:mod:`riser_cli.api`) and the
command line call these."""

from riser_cli.pipeline.outputs import (
    case_inputs,
    check_output_directory,
    check_output_file,
    output_directory,
)
from riser_cli.pipeline.run import (
    assess_loaded,
    present_assessment,
    run_case,
    run_loaded,
    write_results,
)

__all__ = [
    "assess_loaded",
    "present_assessment",
    "case_inputs",
    "check_output_directory",
    "check_output_file",
    "output_directory",
    "run_case",
    "run_loaded",
    "write_results",
]
