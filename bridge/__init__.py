"""The wire: key expressions, validated message schemas, Zenoh session helpers, robot bridges.

Importing it (the `langmap` command and the tests do, before numpy loads) keeps OpenBLAS to one
thread unless the user says otherwise: langmap's matrices are small and its peers share a few
cores, where BLAS threads spin against each other (a 4080 x 454 matrix-vector product took
0.5 ms on one thread, 8-13 ms on two on a loaded 2-core machine).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
