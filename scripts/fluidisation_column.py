# SPDX-License-Identifier: MIT
"""The fluidisation column, YADE's entry: ``yade -n -x scripts/fluidisation_column.py [options]``
(``--help`` lists them; under ``mpiexec -n N`` with ``--mpi``). The job is the package's
(fluidise.column_job: parameters, presets, command line; fluidise.column_scene: the YADE scene), imported
from wherever Python finds it: $PYTHONPATH, an install (``cmake --install``), or, when neither has it,
the build/ of the clone this script is in (scripts/setup.sh builds there)."""
import inspect
import os
import sys

try:
    import fluidise.column_job as job
except ImportError:
    here = os.path.dirname(os.path.abspath(inspect.getframeinfo(inspect.currentframe()).filename))
    sys.path.append(os.path.join(here, "..", "build", "python"))
    import fluidise.column_job as job

job.main(sys.argv[1:], O)  # noqa: F821  (O: YADE's scene, a builtin inside yade)
