"""The wire: key expressions, validated message schemas, Zenoh session helpers, robot bridges.

Importing it (the `langmap` command and the tests do, before numpy loads) keeps OpenBLAS to one
thread unless the user says otherwise: langmap's matrices are small and its peers share a few
cores, where BLAS threads spin against each other (`langmap bench loop`'s cost stage, one
matrix-vector product, fell from 31 to 3 ms p50 on the 2-core machine).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
