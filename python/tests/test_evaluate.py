"""Exact evaluation from Python against `rookie eval`: the hand-made strategy as an r-space
policy, and uniformly random play as per-position weights."""

import unittest

import numpy as np

import rookie
from rookie import krk
from support import rookie_json

FIELDS = ("starts", "mates", "mean_white_moves", "sd_white_moves", "draw_probability",
          "max_white_moves", "forced_draw_starts")


class Exact(unittest.TestCase):
    def assert_same(self, got, expected):
        for field in FIELDS:
            if isinstance(expected[field], float):
                self.assertAlmostEqual(got[field], expected[field], places=9, msg=field)
            else:
                self.assertEqual(got[field], expected[field], field)

    def test_handmade_rspace_is_eval_manual(self):
        policy = krk.handmade_rspace()
        self.assertGreater(len(policy), 100)
        for defender in ("random", "optimal"):
            with self.subTest(defender=defender):
                got = rookie.evaluate_rspace(policy, defender=defender)
                expected = rookie_json("eval", "--strategy", "manual", "--defender", defender)
                self.assert_same(got, expected)
                self.assertEqual(got["defender"], defender)
                self.assertEqual(set(expected) - set(got), set(), "eval --json's fields")

    def test_uniform_weights_are_eval_random(self):
        p = krk.positions()
        self.assertEqual(p["observation"].shape, (175168, 3, 8, 8))
        self.assertEqual(len(p["fen"]), 175168)
        # Against the optimal defender, which converges in a few dozen sweeps (the random king
        # takes a thousand).
        got = rookie.evaluate_positions(p["action_mask"].astype(np.float64), defender="optimal")
        self.assert_same(got, rookie_json("eval", "--strategy", "random", "--defender", "optimal"))
        self.assertGreater(got["draw_probability"], 0.99)

    def test_positions_agree_with_the_environments(self):
        p = krk.positions()
        index = {fen: i for i, fen in enumerate(p["fen"])}
        env = rookie.make("KRK-v0", observation="board", render_mode="ansi")
        rel = rookie.make("KRK-v0", render_mode="ansi")
        for seed in range(20):
            obs, info = env.reset(seed=seed)
            i = index[env.render()]
            self.assertTrue((p["observation"][i] == obs).all())
            self.assertTrue((p["action_mask"][i] == info["action_mask"]).all())
            obs, info = rel.reset(seed=seed)
            i = index[rel.render()]
            self.assertTrue((p["relations"][i] == obs).all())
            self.assertEqual(int(p["rstate"][i]), info["rstate"])
            self.assertTrue((p["raction_mask"][i] == info["action_mask"]).all())

    def test_bad_input(self):
        with self.assertRaisesRegex(ValueError, r"moves must have shape \(175168,\)"):
            rookie.evaluate_positions(np.zeros(10, dtype=np.int64))
        p = krk.positions()
        illegal = np.where(p["action_mask"][:, 0], 1, 0)  # king to a1 where that is illegal...
        illegal[0] = int(np.flatnonzero(~p["action_mask"][0])[0])
        with self.assertRaisesRegex(ValueError, r"position 0 \(.*\): action \d+ is not a legal"):
            rookie.evaluate_positions(illegal)
        weights = p["action_mask"].astype(np.float64)
        weights[5, int(np.flatnonzero(~p["action_mask"][5])[0])] = 0.5
        with self.assertRaisesRegex(ValueError, "position 5 .*not a legal move"):
            rookie.evaluate_positions(weights)
        with self.assertRaisesRegex(ValueError, "defender='nobody'"):
            rookie.evaluate_rspace({}, defender="nobody")
        with self.assertRaisesRegex(ValueError, "r-action 27 is out of range"):
            rookie.evaluate_rspace({5: 27})


if __name__ == "__main__":
    unittest.main()
