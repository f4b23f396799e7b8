"""The DQN baseline: a short run learns (fewer games drawn by the game than random play) and
ends with an exact figure, stored for the report."""

import contextlib
import io
import json
import os
import sqlite3
import tempfile
import unittest

try:
    import torch
except ImportError:  # make deps installs python3-torch; without it this test is skipped
    torch = None

from rookie import dqn
from support import skip


class Dqn(unittest.TestCase):
    def setUp(self):
        if torch is None:
            skip("python3-torch is not installed (make deps installs it)")

    def test_a_short_run_learns_and_is_stored(self):
        with tempfile.TemporaryDirectory() as scratch:
            db = os.path.join(scratch, "t.db")
            out = io.StringIO()
            with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
                dqn.main(["--games", "300", "--checkpoints", "1", "--seed", "3", "--threads", "1",
                          "--json", "--db", db])
            result = json.loads(out.getvalue().splitlines()[-1])
            self.assertEqual(result["games"], 300)
            self.assertGreater(result["curve"][0]["seconds"], 0)
            self.assertTrue(0 <= result["draw_probability"] <= 1)
            for key in ("exact_mean_white_moves", "seconds"):
                self.assertIn(key, result)
            with contextlib.closing(sqlite3.connect(db)) as con:
                rows = con.execute("SELECT name, method, games FROM baseline_run").fetchall()
                self.assertEqual(rows, [("dqn-random-s3", "dqn", 300)])
                self.assertEqual(con.execute("SELECT count(*) FROM baseline_curve").fetchone(), (1,))
        # Learning: the greedy network loses far fewer games to a stalemate or the rook taken
        # than random play does, over the same 500 starts.
        learned = dqn.play(dqn.run.net, 500, 99, "random", torch)
        random = dqn.play(None, 500, 99, "random")
        self.assertLess(learned["draw"], 0.85 * random["draw"], (learned, random))

    def test_bad_flags(self):
        with self.assertRaises(SystemExit), contextlib.redirect_stderr(io.StringIO()):
            dqn.main(["--games", "0"])
        with self.assertRaises(SystemExit), contextlib.redirect_stderr(io.StringIO()):
            dqn.main(["--defender", "nobody"])


if __name__ == "__main__":
    unittest.main()
