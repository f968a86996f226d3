"""The one entry point the command line calls: run a case, write its results."""

from riser_cli.pipeline.outputs import (
    case_inputs,
    check_output_directory,
    check_output_file,
    output_directory,
)
from riser_cli.pipeline.run import run_case, run_loaded, write_results

__all__ = [
    "case_inputs",
    "check_output_directory",
    "check_output_file",
    "output_directory",
    "run_case",
    "run_loaded",
    "write_results",
]
