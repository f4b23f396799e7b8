"""What the Python tests share: the rookie binary (ROOKIE_BINARY, set by CTest) and skipping.

A test that cannot run here is skipped (ctest shows it as skipped: python/CMakeLists.txt's
SKIP_REGULAR_EXPRESSION), except under ROOKIE_FAIL_ON_SKIP (set by .ci/run, as for the C++
tests: tests/skip.hpp), where a skip is a failure."""

import json
import os
import subprocess
import tempfile
import unittest

BINARY = os.environ.get("ROOKIE_BINARY")


def skip(why):
    strict = os.environ.get("ROOKIE_FAIL_ON_SKIP", "")
    if strict not in ("", "0"):
        raise AssertionError(f"ROOKIE_FAIL_ON_SKIP is set, so a test may not skip: {why}")
    raise unittest.SkipTest(why)


def rookie_json(*args, stdin=None):
    """Runs the rookie binary with --json and returns its JSON (one object per line: a list
    when there are several)."""
    if not BINARY:
        skip("ROOKIE_BINARY is not set (run the tests through ctest)")
    with tempfile.TemporaryDirectory() as scratch:
        out = subprocess.run([BINARY, *args, "--json", "--db", os.path.join(scratch, "t.db")],
                             input=stdin, capture_output=True, text=True, check=True)
    lines = [json.loads(line) for line in out.stdout.splitlines() if line.strip()]
    return lines[0] if len(lines) == 1 else lines


FILES = "abcdefghijklmnop"


def fen_from(n, pieces, side):
    """The FEN of an n x n board: pieces maps square names ("a10") to "K", "R" or "k"."""
    rows = []
    for rank in range(n, 0, -1):
        row, empty = "", 0
        for f in range(n):
            piece = pieces.get(f"{FILES[f]}{rank}")
            if piece:
                row += (str(empty) if empty else "") + piece
                empty = 0
            else:
                empty += 1
        rows.append(row + (str(empty) if empty else ""))
    return "/".join(rows) + f" {side} - - 0 1"
