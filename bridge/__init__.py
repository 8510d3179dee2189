"""The wire: key expressions, validated message schemas, Zenoh session helpers, robot bridges.

Importing it (the `langmap` command and the tests do, before numpy loads) keeps OpenBLAS to one
thread unless the user says otherwise: langmap's matrices are small and its peers share a few
cores, where BLAS threads spin against each other once other work loads the machine (the
decision's cost stage went from about 3 to 11 ms p50 on the 2-core machine under load).
"""

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
