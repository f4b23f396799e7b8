"""What the Python tests share: the rookie binary (ROOKIE_BINARY, set by CTest) and a scratch
directory per test."""

import json
import os
import subprocess
import tempfile
import unittest

BINARY = os.environ.get("ROOKIE_BINARY")


def rookie_json(*args, stdin=None):
    """Runs the rookie binary with --json and returns its JSON (one object per line: a list
    when there are several)."""
    if not BINARY:
        raise unittest.SkipTest("ROOKIE_BINARY is not set (run the tests through ctest)")
    with tempfile.TemporaryDirectory() as scratch:
        out = subprocess.run([BINARY, *args, "--json", "--db", os.path.join(scratch, "t.db")],
                             input=stdin, capture_output=True, text=True, check=True)
    lines = [json.loads(line) for line in out.stdout.splitlines() if line.strip()]
    return lines[0] if len(lines) == 1 else lines
