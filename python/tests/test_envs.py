"""Gymnasium API conformance of KRK-v0, Grid-v0 and Taxi-v0, single and batched."""

import unittest

import numpy as np

import rookie
from rookie import krk
from support import rookie_json

CONFIGS = [("KRK-v0", {"observation": "relational"}),
           ("KRK-v0", {"observation": "board", "defender": "optimal"}),
           ("Grid-v0", {"size": (4, 3)}), ("Grid-v0", {"observation": "relational"}),
           ("Taxi-v0", {}), ("Taxi-v0", {"variant": "modified", "observation": "relational"})]


def first_legal(info):
    return int(np.flatnonzero(info["action_mask"])[0])


def episode(env, seed, rng_seed, limit=400):
    """One episode with random offered actions: every (obs, reward, terminated, truncated)."""
    rng = np.random.default_rng(rng_seed)
    obs, info = env.reset(seed=seed)
    out = [(np.array(obs).tolist(), None, False, False)]
    for _ in range(limit):
        a = int(rng.choice(np.flatnonzero(info["action_mask"])))
        obs, reward, terminated, truncated, info = env.step(a)
        out.append((np.array(obs).tolist(), reward, terminated, truncated))
        if terminated or truncated:
            break
    return out


class Api(unittest.TestCase):
    def test_same_seed_same_episode(self):
        for env_id, kw in CONFIGS:
            with self.subTest(env=env_id, **kw):
                a, b = rookie.make(env_id, **kw), rookie.make(env_id, **kw)
                first = episode(a, 7, 1)
                self.assertEqual(first, episode(b, 7, 1))
                self.assertEqual(first, episode(a, 7, 1))  # reseeding the same env
                episodes = {str(episode(a, s, 1)) for s in range(8)}
                self.assertGreater(len(episodes), 1, "different seeds give different episodes")

    def test_without_a_seed_each_env_draws_its_own(self):
        a, b = rookie.make("KRK-v0", render_mode="ansi"), rookie.make("KRK-v0", render_mode="ansi")
        starts = []
        for env in (a, b):
            env.reset()
            starts.append([env.render()] + [env.reset() and env.render() for _ in range(4)])
        self.assertNotEqual(starts[0], starts[1])
        vec = rookie.make_vec("KRK-v0", num_envs=4)
        obs, info = vec.reset()
        self.assertGreater(len({vec.render(i) for i in range(4)}), 1)

    def test_observations_and_actions_inside_their_spaces(self):
        for env_id, kw in CONFIGS:
            with self.subTest(env=env_id, **kw):
                env = rookie.make(env_id, **kw)
                rng = np.random.default_rng(3)
                for seed in range(5):
                    obs, info = env.reset(seed=seed)
                    self.assertTrue(env.observation_space.contains(obs), obs)
                    self.assertEqual(info["action_mask"].shape, (env.action_space.n,))
                    done = False
                    while not done:
                        a = int(rng.choice(np.flatnonzero(info["action_mask"])))
                        self.assertTrue(env.action_space.contains(a))
                        obs, reward, terminated, truncated, info = env.step(a)
                        self.assertTrue(env.observation_space.contains(obs), obs)
                        self.assertIsInstance(reward, float)
                        done = terminated or truncated
                if env_id == "KRK-v0":
                    self.assertEqual(env.action_space.n, 27 if kw["observation"] == "relational"
                                     else 128)
                    shape = (26,) if kw["observation"] == "relational" else (3, 8, 8)
                    self.assertEqual(env.observation_space.shape, shape)
        self.assertEqual(rookie.make("Taxi-v0").observation_space.n, 500)  # Taxi-v3's ids

    def test_masks_are_the_engines_offered_ractions_and_legal_moves(self):
        relational = rookie.make("KRK-v0", render_mode="ansi")
        board = rookie.make("KRK-v0", observation="board", render_mode="ansi")
        tb = rookie.Tablebase()
        for seed in range(4):
            obs, info = relational.reset(seed=seed)
            fen = relational.render()
            explained = rookie_json("explain", fen)
            self.assertEqual(info["rstate"], explained["rstate"])
            self.assertEqual(info["rstate"], krk.rstate_key(obs))
            offered = [r["applicable"] and len(r["moves"]) > 0 for r in explained["ractions"]]
            self.assertEqual(info["action_mask"].tolist(), offered, fen)
            obs, info = board.reset(seed=seed)
            fen = board.render()
            legal = sorted(krk.move_action(fen, m["uci"]) for m in tb.probe(fen)["moves"])
            self.assertEqual(np.flatnonzero(info["action_mask"]).tolist(), legal, fen)
            for a in legal:
                self.assertEqual(krk.move_action(fen, krk.action_move(fen, a)), a)

    def test_fifty_move_rule_truncates(self):
        # White always plays its slowest winning move, so it neither mates nor loses the rook.
        env = rookie.make("KRK-v0", observation="board", defender="optimal", render_mode="ansi")
        tb = rookie.Tablebase()
        obs, info = env.reset(seed=11)
        for move in range(1, 51):
            fen = env.render()
            winning = [m for m in tb.probe(fen)["moves"]
                       if m["category"] == "loss" and not m["checkmate"]]
            slowest = min(winning, key=lambda m: m["dtm"])
            obs, reward, terminated, truncated, info = env.step(krk.move_action(fen, slowest["uci"]))
            self.assertFalse(terminated, f"move {move}")
            self.assertEqual(truncated, move == 50, f"move {move}")
        self.assertEqual(reward, -1.0)
        self.assertEqual(info["steps"], 50)
        with self.assertRaises(RuntimeError):
            env.step(first_legal(info))
        # The grid's and the taxi's episode limits: walk into the north wall for ever.
        for env_id, kw, limit in (("Grid-v0", {"size": (5, 5)}, 200), ("Taxi-v0", {}, 200)):
            env = rookie.make(env_id, **kw)
            env.reset(seed=0)
            north = 0 if env_id == "Grid-v0" else 1
            steps = 0
            while True:
                _, _, terminated, truncated, info = env.step(north)
                steps += 1
                if terminated or truncated:
                    break
            if truncated:
                self.assertEqual(steps, limit)

    def test_bad_input(self):
        with self.assertRaisesRegex(ValueError, "unknown environment 'Chess-v0'"):
            rookie.make("Chess-v0")
        with self.assertRaisesRegex(TypeError, "unexpected option 'colour'"):
            rookie.make("KRK-v0", colour="white")
        with self.assertRaisesRegex(ValueError, "observation='pixels'"):
            rookie.make("KRK-v0", observation="pixels")
        with self.assertRaisesRegex(ValueError, "variant='huge': expected one of 'classic'"):
            rookie.make("Taxi-v0", variant="huge")
        with self.assertRaisesRegex(ValueError, "size="):
            rookie.make("Grid-v0", size=(0, 5))
        with self.assertRaisesRegex(ValueError, "size=6: KRK-v0 plays on the 8x8 board only"):
            rookie.make("KRK-v0", size=6)
        # The options and their defaults are the C++ registry's (experiments/registry.hpp).
        self.assertEqual(rookie.envs.defaults("KRK-v0"),
                         {"observation": "relational", "defender": "random", "size": 8})
        self.assertEqual(rookie.envs.defaults("rookie/Grid-v0"),
                         {"observation": "primitive", "size": (5, 5)})
        self.assertEqual(rookie.envs.defaults("Taxi-v0"),
                         {"observation": "primitive", "variant": "classic"})
        env = rookie.make("rookie/KRK-v0")
        with self.assertRaisesRegex(RuntimeError, "call reset"):
            env.step(0)
        obs, info = env.reset(seed=1)
        masked = int(np.flatnonzero(~info["action_mask"])[0])
        with self.assertRaisesRegex(ValueError, f"action {masked} is not offered"):
            env.step(masked)
        with self.assertRaisesRegex(ValueError, "out of range"):
            env.step(27)
        self.assertEqual(env.step(first_legal(info))[4]["steps"], 1)  # nothing moved before


class Vector(unittest.TestCase):
    def test_copy_i_is_the_single_env_seeded_seed_plus_i(self):
        for env_id, kw in CONFIGS:
            with self.subTest(env=env_id, **kw):
                vec = rookie.make_vec(env_id, num_envs=3, **kw)
                obs, info = vec.reset(seed=20)
                single = rookie.make(env_id, **kw)
                s_obs, s_info = single.reset(seed=22)
                self.assertEqual(np.array(obs[2]).tolist(), np.array(s_obs).tolist())
                for _ in range(300):
                    actions = info["action_mask"].argmax(axis=1)
                    obs, reward, terminated, truncated, info = vec.step(actions)
                    s_obs, s_reward, s_term, s_trunc, s_info = single.step(int(actions[2]))
                    self.assertEqual(reward[2], s_reward)
                    self.assertEqual(bool(terminated[2]), s_term)
                    self.assertEqual(bool(truncated[2]), s_trunc)
                    if s_term or s_trunc:
                        self.assertTrue(info["_final_observation"][2])
                        self.assertEqual(np.array(info["final_observation"][2]).tolist(),
                                         np.array(s_obs).tolist())
                        break
                    self.assertEqual(np.array(obs[2]).tolist(), np.array(s_obs).tolist())
                self.assertTrue(vec.single_observation_space.contains(obs[0]))

    def test_a_bad_action_moves_no_copy(self):
        vec = rookie.make_vec("KRK-v0", num_envs=4)
        obs, info = vec.reset(seed=1)
        actions = info["action_mask"].argmax(axis=1)
        actions[3] = int(np.flatnonzero(~info["action_mask"][3])[0])
        with self.assertRaisesRegex(ValueError, "environment 3"):
            vec.step(actions)
        self.assertTrue((vec._batch.steps() == 0).all())
        with self.assertRaisesRegex(ValueError, "expected 4 actions"):
            vec.step(actions[:2])
        with self.assertRaisesRegex(ValueError, "num_envs=0"):
            rookie.make_vec("Grid-v0", num_envs=0)


if __name__ == "__main__":
    unittest.main()
