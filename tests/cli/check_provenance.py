"""Checks that every given HDF5 file carries the run's provenance as root attributes: program,
version, git hash, the full parameter text, the command line, host, start and end time, and the
threads or processes that ran it.

    check_provenance.py FILE.h5...
"""
import sys

import h5py

required = ["program", "version", "git_hash", "parameters", "command_line", "host", "start_time", "end_time"]
failed = False
for path in sys.argv[1:]:
    with h5py.File(path, "r") as f:
        attrs = f.attrs
        missing = [k for k in required if k not in attrs]
        if "threads" not in attrs and "processes" not in attrs:
            missing.append("threads or processes")
        empty = [k for k in ("parameters", "git_hash", "start_time") if k in attrs and not str(attrs[k]).strip()]
        if missing or empty:
            print(f"FAIL {path}: provenance lacks {missing}, empty {empty}")
            failed = True
        else:
            print(f"ok   {path}: provenance of {attrs['program']}")
sys.exit(1 if failed else 0)
