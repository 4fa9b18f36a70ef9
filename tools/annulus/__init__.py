"""USER-ANNULUS's Python tools as one package (docs/python.rst).

    import annulus
    f = annulus.read_fields("fields.txt")    # FILE with FILE.z, FILE.r, ...

annulus.fields reads and checks a field-file set; annulus.plot,
annulus.crosscheck, annulus.phase_map, annulus.pept and annulus.sweep are
the tools annulus-plot, annulus-crosscheck, annulus-phase-map, annulus-pept
and annulus-sweep (their main(argv) is what the executables in tools/ run;
annulus.sweep_run holds the points of a sweep for both sweeping tools);
annulus.lammps_tracers converts LAMMPS tracer dumps for annulus-pept. Put
tools/ on sys.path (or PYTHONPATH=tools) to import it. Needs numpy (and matplotlib for the figures), imported where
they are used.
"""
from . import crosscheck, fields, lammps_tracers, pept, phase_map, plot, sweep
from .fields import (BIN_COLUMNS, SHARED_LINES, SUPPORTED_FORMAT, DataSet, FieldFile,
                     InputError, read_fields)

__all__ = ["BIN_COLUMNS", "SHARED_LINES", "SUPPORTED_FORMAT", "DataSet", "FieldFile",
           "InputError", "read_fields", "crosscheck", "fields", "lammps_tracers", "pept",
           "phase_map", "plot", "sweep"]
