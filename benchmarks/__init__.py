"""Speed and comparison scripts (benchmarks/README.md): ``python benchmarks/<name>.py`` or
``python -m benchmarks.<name>`` from the repository root, the package installed."""
