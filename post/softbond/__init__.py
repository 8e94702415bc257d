"""softbond: the Python toolkit of the softbond LIGGGHTS extension (doc/toolkit.md).

The command line is `bin/softbond SUBCOMMAND ...` (or `python3 -m softbond` with post/ on
PYTHONPATH); every module is importable on its own.
"""
