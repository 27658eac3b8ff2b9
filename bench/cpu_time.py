#!/usr/bin/env python3
"""Runs a command and writes the CPU seconds it used, user and system ("U S", microseconds),
to a file: GNU time's -f "%U %S" at a finer clock (GNU time rounds to 0.01 s, which makes
the peer suite's ratios of millisecond runs meaningless). Children the command waited for are
counted, as GNU time counts them. Exits with the command's status (128 + N when a signal N
ended it).

    bench/cpu_time.py OUTPUT COMMAND [ARGUMENT]...
"""
import resource
import subprocess
import sys

if len(sys.argv) < 3:
    sys.exit("usage: cpu_time.py OUTPUT COMMAND [ARGUMENT]...")
before = resource.getrusage(resource.RUSAGE_CHILDREN)
try:
    status = subprocess.call(sys.argv[2:])
except OSError as error:
    sys.exit("cpu_time.py: %s: %s" % (sys.argv[2], error.strerror))
after = resource.getrusage(resource.RUSAGE_CHILDREN)
with open(sys.argv[1], "w") as out:
    out.write("%.6f %.6f\n" % (after.ru_utime - before.ru_utime, after.ru_stime - before.ru_stime))
sys.exit(128 - status if status < 0 else status)
