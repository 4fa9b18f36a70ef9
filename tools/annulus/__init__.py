"""USER-ANNULUS's Python tools as one package (docs/python.rst).

    import annulus
    f = annulus.read_fields("fields.txt")    # FILE with FILE.z, FILE.r, ...

annulus.fields reads and checks a field-file set; annulus.plot,
annulus.crosscheck and annulus.phase_map are the tools annulus-plot,
annulus-crosscheck and annulus-phase-map (their main(argv) is what the
executables in tools/ run). Put tools/ on sys.path (or PYTHONPATH=tools)
to import it. Needs numpy (and matplotlib for the figures), imported where
they are used.
"""
from . import crosscheck, fields, phase_map, plot
from .fields import (BIN_COLUMNS, SHARED_LINES, SUPPORTED_FORMAT, DataSet, FieldFile,
                     InputError, read_fields)

__all__ = ["BIN_COLUMNS", "SHARED_LINES", "SUPPORTED_FORMAT", "DataSet", "FieldFile",
           "InputError", "read_fields", "crosscheck", "fields", "phase_map", "plot"]
