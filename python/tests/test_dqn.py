"""The DQN baseline: a short run ends with an exact figure, stored for the report.

It checks no learning. The check it had (the greedy network of 300 games loses fewer of 500
played games to a stalemate or the rook taken than random play) is passed by an untrained
network as well: measured on seeds 1-3, untrained networks lost 41-49% of them that way and
trained ones 42-62% (seeds 1-5), against 71% for random play, since a network that shuffles
its pieces draws by the fifty-move rule instead. In mate-in-one positions the trained networks
of seeds 1-3 mated in 5-11% of 300, the untrained ones in 2-11%. After 300 games this DQN has
not learned anything a test can tell apart from its start (docs/python.md)."""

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

    def test_a_short_run_is_evaluated_and_stored(self):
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
        # The played-games protocol over the greedy network: shares that add up.
        learned = dqn.play(dqn.run.net, 100, 99, "random", torch)
        self.assertAlmostEqual(sum(learned.values()), 1.0)

    def test_bad_flags(self):
        with self.assertRaises(SystemExit), contextlib.redirect_stderr(io.StringIO()):
            dqn.main(["--games", "0"])
        with self.assertRaises(SystemExit), contextlib.redirect_stderr(io.StringIO()):
            dqn.main(["--defender", "nobody"])


if __name__ == "__main__":
    unittest.main()
