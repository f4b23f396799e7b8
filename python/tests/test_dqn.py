"""The DQN baseline: a short run ends with an exact figure, stored for the report; on the
relational view a short run learns.

The board view's 300 games teach nothing a test can tell apart from the untrained network (see
test_a_short_run_is_evaluated_and_stored). The relational view's learning check has its margin
from seeds 1-6, measured with OpenBLAS (make deps): after 1,500 games the greedy networks mated
from every start in 9.18 to 9.91 exact white moves against the random king; the same untrained
networks drew from every start (seeds 1, 4, 5), from 0.3% or 49% of them (2, 6), or mated in
56.85 (3). The check asks for mate from every start in at most 10.5.
"""

import contextlib
import io
import json
import os
import sqlite3
import tempfile
import unittest

import numpy as np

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

    def test_the_relational_view_learns_in_1500_games(self):
        out = io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
            dqn.main(["--view", "relational", "--games", "1500", "--checkpoints", "1", "--seed",
                      "3", "--threads", "1", "--json", "--no-store"])
        result = json.loads(out.getvalue().splitlines()[-1])
        self.assertEqual(result["method"], "dqn-custom/relational")
        self.assertEqual(result["curve"][-1]["mates"], 175168)
        self.assertLess(result["draw_probability"], 1e-9)
        self.assertLessEqual(result["exact_mean_white_moves"], 10.5)
        self.assertEqual(result["settings"]["network"], "26-128-128-27 MLP, ReLU")

    def test_the_method_names_the_settings(self):
        def method(flags):
            args = dqn._parser().parse_args(flags)
            dqn._resolve(args)
            return args.method, args.replay_ratio

        self.assertEqual(method([]), ("dqn", 0.125))
        self.assertEqual(method(["--replay-ratio", "0.125"]), ("dqn", 0.125))
        tuned = dqn.TUNED["relational"]["replay_ratio"]
        self.assertEqual(method(["--tuned", "--view", "relational"]),
                         ("dqn-tuned/relational", tuned))
        self.assertEqual(method(["--tuned", "--view", "relational", "--n-step", "3"])[0],
                         "dqn-tuned/relational")
        self.assertEqual(method(["--tuned", "--view", "board", "--replay-ratio", "2"]),
                         ("dqn-custom/board", 2.0))
        self.assertEqual(method(["--view", "relational"])[0], "dqn-custom/relational")

    def test_onehot_inputs_are_one_unit_per_rstate(self):
        from rookie import krk
        start = krk.positions()
        inputs = dqn.Inputs("onehot", 26)
        keys = np.unique(start["rstate"])
        self.assertEqual(inputs.width, len(keys))
        rows = inputs(start["relations"][::5000])
        self.assertTrue((rows.sum(axis=1) == 1).all())
        self.assertEqual(keys[rows.argmax(axis=1)].tolist(), start["rstate"][::5000].tolist())
        bits = dqn.Inputs("bits", 26)
        self.assertEqual(bits(start["relations"][:3]).tolist(), start["relations"][:3].tolist())

    def test_bad_flags(self):
        with self.assertRaises(SystemExit), contextlib.redirect_stderr(io.StringIO()):
            dqn.main(["--games", "0"])
        with self.assertRaises(SystemExit), contextlib.redirect_stderr(io.StringIO()):
            dqn.main(["--defender", "nobody"])
        for bad in (["--at", "5000,x"], ["--at", "0"], ["--at", "100,200", "--games", "100"],
                    ["--replay-ratio", "0"], ["--n-step", "0"], ["--epsilon-until", "-1"],
                    ["--layers", "0"], ["--features", "onehot"]):
            with self.subTest(flags=bad), self.assertRaises(SystemExit) as e, \
                    contextlib.redirect_stderr(io.StringIO()):
                dqn.main(bad + ["--no-store"])
            self.assertIn("rookie.dqn: --", str(e.exception.code))


if __name__ == "__main__":
    unittest.main()
