"""Gymnasium API conformance of KRK-v0, Grid-v0 and Taxi-v0, single and batched; KRK-v0 on
the n x n boards against the tablebase, the command line and the 8x8 code."""

import collections
import contextlib
import copy
import hashlib
import importlib
import importlib.util
import io
import pickle
import re
import unittest
import warnings

import numpy as np

import rookie
from rookie import _rookie, krk
from support import FILES, fen_from, rookie_json

CONFIGS = [("KRK-v0", {"observation": "relational"}),
           ("KRK-v0", {"observation": "board", "defender": "optimal"}),
           ("KRK-v0", {"size": 5}), ("KRK-v0", {"size": 12, "observation": "board"}),
           ("KRK-v0", {"size": 12, "defender": "optimal"}),
           ("Grid-v0", {"size": (4, 3)}), ("Grid-v0", {"observation": "relational"}),
           ("Taxi-v0", {}), ("Taxi-v0", {"variant": "modified", "observation": "relational"})]


# ---- KRK positions in Python, from the FEN alone (for the n x n checks) ---------------------

def pieces_of(fen):
    """(n, {square: piece}, side to move) of a FEN; squares named as in UCI ("a10")."""
    placement, side = fen.split()[:2]
    ranks = placement.split("/")
    pieces = {}
    for i, row in enumerate(ranks):
        f = 0
        for token in re.findall(r"\d+|\D", row):
            if token.isdigit():
                f += int(token)
            else:
                pieces[f"{FILES[f]}{len(ranks) - i}"] = token
                f += 1
    return len(ranks), pieces, side


def after(fen, uci):
    """The FEN after a move; what stands on the target is taken."""
    n, pieces, side = pieces_of(fen)
    origin, target = re.fullmatch(r"([a-p]\d+)([a-p]\d+)", uci).groups()
    pieces[target] = pieces.pop(origin)
    return fen_from(n, pieces, "b" if side == "w" else "w")


def placement(fen):
    """A FEN's board and side to move, without the clocks."""
    return " ".join(fen.split()[:2])


def planes_of(fen):
    """The board view's observation of a FEN: planes K, R, k; [plane, rank, file]."""
    n, pieces, _ = pieces_of(fen)
    out = np.zeros((3, n, n), dtype=np.uint8)
    for square, piece in pieces.items():
        out["KRk".index(piece), int(square[1:]) - 1, FILES.index(square[0])] = 1
    return out


def check_board_mask(test, board, tb, seed):
    """Resets the board view: its mask must be the tablebase's legal moves, each action the
    encoding of its move. Returns the legal actions."""
    _, info = board.reset(seed=seed)
    fen = board.render()
    legal = sorted(krk.move_action(fen, m["uci"]) for m in tb.probe(fen)["moves"])
    test.assertEqual(np.flatnonzero(info["action_mask"]).tolist(), legal, fen)
    for a in legal:
        test.assertEqual(krk.move_action(fen, krk.action_move(fen, a)), a)
    return legal


def first_legal(info):
    return int(np.flatnonzero(info["action_mask"])[0])


def episode(env, seed, rng_seed, limit=400, options=None):
    """One episode with random offered actions: every (obs, reward, terminated, truncated)."""
    rng = np.random.default_rng(rng_seed)
    obs, info = env.reset(seed=seed, options=options)
    out = [(np.array(obs).tolist(), None, False, False)]
    for _ in range(limit):
        a = int(rng.choice(np.flatnonzero(info["action_mask"])))
        obs, reward, terminated, truncated, info = env.step(a)
        out.append((np.array(obs).tolist(), reward, terminated, truncated))
        if terminated or truncated:
            break
    return out


def episode_from(env, fen, seed, rng_seed, limit=400):
    """episode() from a FEN start."""
    return episode(env, seed, rng_seed, limit, options={"fen": fen})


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
                    n = kw.get("size", 8)
                    relational = kw.get("observation", "relational") == "relational"
                    self.assertEqual(env.action_space.n, 27 if relational else 2 * n * n)
                    shape = (26,) if relational else (3, n, n)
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
            check_board_mask(self, board, tb, seed)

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
        # The options and their defaults are the C++ registry's (experiments/registry.hpp).
        self.assertEqual(rookie.envs.defaults("KRK-v0"),
                         {"observation": "relational", "defender": "random", "size": 8,
                          "illegal_action": "penalty"})
        self.assertEqual(rookie.envs.defaults("rookie/Grid-v0"),
                         {"observation": "primitive", "size": (5, 5), "illegal_action": "penalty"})
        self.assertEqual(rookie.envs.defaults("Taxi-v0"),
                         {"observation": "primitive", "variant": "classic",
                          "illegal_action": "penalty"})
        env = rookie.make("rookie/KRK-v0", illegal_action="raise")
        with self.assertRaisesRegex(RuntimeError, "call reset"):
            env.step(0)
        obs, info = env.reset(seed=1)
        masked = int(np.flatnonzero(info["action_mask"] == 0)[0])
        with self.assertRaisesRegex(ValueError, f"action {masked} is not offered"):
            env.step(masked)
        with self.assertRaisesRegex(ValueError, "out of range"):
            env.step(27)
        self.assertEqual(env.step(first_legal(info))[4]["steps"], 1)  # nothing moved before


class Vector(unittest.TestCase):
    def test_copy_i_is_the_single_env_seeded_seed_plus_i(self):
        # Both autoreset modes, copy 2 against the single environment seeded seed + 2, through
        # the end of its first episode and the start of the next.
        for (env_id, kw), mode in zip(CONFIGS * 2, ["same_step"] * len(CONFIGS) +
                                      ["next_step"] * len(CONFIGS)):
            with self.subTest(env=env_id, mode=mode, **kw):
                vec = rookie.make_vec(env_id, num_envs=3, autoreset_mode=mode, **kw)
                obs, info = vec.reset(seed=20)
                single = rookie.make(env_id, **kw)
                s_obs, s_info = single.reset(seed=22)
                self.assertEqual(np.array(obs[2]).tolist(), np.array(s_obs).tolist())
                for _ in range(300):
                    actions = info["action_mask"].argmax(axis=1)
                    obs, reward, terminated, truncated, info = vec.step(actions)
                    s_obs, s_reward, s_term, s_trunc, s_info = single.step(int(actions[2]))
                    self.assertEqual((reward[2], bool(terminated[2]), bool(truncated[2])),
                                     (s_reward, s_term, s_trunc))
                    if s_term or s_trunc:
                        break
                    self.assertEqual(np.array(obs[2]).tolist(), np.array(s_obs).tolist())
                    self.assertEqual(info["steps"][2], s_info["steps"])
                else:
                    self.fail("no episode ended in 300 steps")
                final, final_steps = s_obs, s_info["steps"]
                s_obs, s_info = single.reset()  # the next episode, from the same generator
                if mode == "same_step":
                    self.assertTrue(info["_final_obs"][2] and info["_final_info"][2])
                    self.assertEqual(np.array(info["final_obs"][2]).tolist(),
                                     np.array(final).tolist())
                    self.assertEqual(info["final_info"]["steps"][2], final_steps)
                    self.assertEqual(info["steps"][2], 0)
                else:
                    self.assertNotIn("final_obs", info)
                    self.assertEqual(np.array(obs[2]).tolist(), np.array(final).tolist())
                    # The next step starts the next episode; its action (out of range) is ignored.
                    actions = info["action_mask"].argmax(axis=1)
                    actions[2] = 10 ** 6
                    obs, reward, terminated, truncated, info = vec.step(actions)
                    self.assertEqual((reward[2], bool(terminated[2]), bool(truncated[2])),
                                     (0.0, False, False))
                self.assertEqual(np.array(obs[2]).tolist(), np.array(s_obs).tolist())
                np.testing.assert_array_equal(info["action_mask"][2], s_info["action_mask"])
                self.assertTrue(vec.single_observation_space.contains(obs[0]))
                self.assertTrue(vec.observation_space.contains(obs))

    def test_a_bad_action_moves_no_copy(self):
        vec = rookie.make_vec("KRK-v0", num_envs=4, illegal_action="raise")
        obs, info = vec.reset(seed=1)
        actions = info["action_mask"].argmax(axis=1)
        actions[3] = int(np.flatnonzero(info["action_mask"][3] == 0)[0])
        with self.assertRaisesRegex(ValueError, "environment 3"):
            vec.step(actions)
        self.assertTrue((vec._batch.steps() == 0).all())
        with self.assertRaisesRegex(ValueError, "expected 4 actions"):
            vec.step(actions[:2])
        with self.assertRaisesRegex(ValueError, "num_envs=0"):
            rookie.make_vec("Grid-v0", num_envs=0)


# ---- The ecosystem's contract (Gymnasium 1.x, Stable-Baselines3, sb3-contrib) -------------
# Gymnasium and SB3 are not Debian packages, so these tests hold rookie to the parts of their
# contracts that their checkers and algorithms use, without them (docs/python.md lists the
# by-hand runs of the real checkers).

MASKED = [("KRK-v0", {}), ("KRK-v0", {"observation": "board", "size": 5}),
          ("Grid-v0", {"observation": "relational"}), ("Taxi-v0", {"observation": "relational"})]
PENALTY = {"KRK-v0": -1.0, "Grid-v0": -1.0, "Taxi-v0": -10.0}


def unoffered(info):
    return int(np.flatnonzero(info["action_mask"] == 0)[0])


def masked_start(env):
    """The first seed whose start does not offer every action, reset to it."""
    for seed in range(100):
        obs, info = env.reset(seed=seed)
        if (info["action_mask"] == 0).any():
            return seed, obs, info
    raise AssertionError("every start offers every action")


def same(a, b):
    return np.array(a).tolist() == np.array(b).tolist()


def check_env_like(test, env):
    """What gymnasium.utils.env_checker.check_env and SB3's check_env do, where it can fail."""
    result = env.reset()
    test.assertIsInstance(result, tuple)
    obs, info = result
    test.assertTrue(env.observation_space.contains(obs))
    test.assertIsInstance(info, dict)
    obs1, _ = env.reset(seed=123)
    obs2, _ = env.reset()
    obs3, _ = env.reset(seed=123)
    obs4, _ = env.reset()
    test.assertTrue(same(obs1, obs3) and same(obs2, obs4), "seeded resets are deterministic")
    env.reset(options={})
    # An action sampled without the mask, as the checkers step.
    env.action_space.seed(123)
    action = env.action_space.sample()
    env.reset(seed=123)
    first = env.step(action)
    env.reset(seed=123)
    second = env.step(action)
    test.assertEqual(len(first), 5)
    test.assertTrue(same(first[0], second[0]))
    test.assertEqual(first[1:4], second[1:4])
    test.assertIsInstance(first[1], float)
    test.assertIs(type(first[2]), bool)
    test.assertFalse(first[3], "truncated after one step")
    test.assertEqual(first[4].keys(), second[4].keys())
    for key in first[4]:
        test.assertTrue(same(first[4][key], second[4][key]), key)
    test.assertTrue(env.observation_space.contains(first[0]))


class Contract(unittest.TestCase):
    def test_the_checkers_steps_pass_on_every_environment(self):
        for env_id, kw in CONFIGS + [("KRK-v0", {"illegal_action": "terminate"}),
                                     ("Taxi-v0", {"observation": "relational",
                                                  "illegal_action": "terminate"})]:
            with self.subTest(env=env_id, **kw):
                check_env_like(self, rookie.make(env_id, **kw))

    def test_an_unoffered_action_costs_the_penalty_and_moves_nothing(self):
        for env_id, kw in MASKED:
            with self.subTest(env=env_id, **kw):
                env = rookie.make(env_id, render_mode="ansi", **kw)
                seed, obs, info = masked_start(env)
                before, a = env.render(), unoffered(info)
                obs2, reward, terminated, truncated, info2 = env.step(a)
                self.assertEqual((reward, terminated, truncated), (PENALTY[env_id], False, False))
                self.assertTrue(info2["illegal_action"])
                self.assertFalse(info2["success"])
                self.assertTrue(same(obs, obs2))
                self.assertEqual(env.render(), before)
                self.assertEqual(info2["steps"], 1)
                offered = first_legal(info2)
                self.assertFalse(env.step(offered)[4]["illegal_action"])
                # terminate: the episode ends there; raise: ValueError, nothing moves.
                env = rookie.make(env_id, illegal_action="terminate", **kw)
                obs, info = env.reset(seed=seed)
                obs2, reward, terminated, truncated, info2 = env.step(unoffered(info))
                self.assertEqual((reward, terminated, truncated), (PENALTY[env_id], True, False))
                self.assertTrue(info2["illegal_action"] and same(obs, obs2))
                with self.assertRaisesRegex(RuntimeError, "call reset"):
                    env.step(offered)
                env = rookie.make(env_id, illegal_action="raise", **kw)
                _, info = env.reset(seed=seed)
                with self.assertRaisesRegex(ValueError, "is not offered here.*illegal_action="):
                    env.step(unoffered(info))
                self.assertEqual(env.step(first_legal(info))[4]["steps"], 1)
        with self.assertRaisesRegex(ValueError, "illegal_action='never'"):
            rookie.make("KRK-v0", illegal_action="never")

    def test_unoffered_actions_count_towards_the_step_limit(self):
        for env_id, kw, limit in (("KRK-v0", {}, 50), ("Grid-v0", {"observation": "relational"},
                                                       200)):
            env = rookie.make(env_id, **kw)
            obs, info = env.reset(seed=0)
            for step in range(1, limit + 1):
                a = unoffered(info) if (info["action_mask"] == 0).any() else 0
                obs, reward, terminated, truncated, info = env.step(a)
                if terminated:
                    break
                self.assertEqual(truncated, step == limit, (env_id, step))
            self.assertTrue(truncated or terminated)

    def test_masks_are_int8_advice_and_bool_for_maskable_ppo(self):
        for env_id, kw in MASKED:
            with self.subTest(env=env_id, **kw):
                env = rookie.make(env_id, **kw)
                obs, info = env.reset(seed=2)
                mask = info["action_mask"]
                self.assertEqual((mask.dtype, mask.shape), (np.int8, (env.action_space.n,)))
                self.assertEqual(env.action_masks().dtype, np.bool_)
                np.testing.assert_array_equal(env.action_masks(), mask == 1)
                env.action_space.seed(0)
                for _ in range(20):  # Discrete.sample(mask=...) takes Gymnasium's int8 mask
                    self.assertEqual(mask[env.action_space.sample(mask=mask)], 1)
                vec = rookie.make_vec(env_id, num_envs=3, **kw)
                _, info = vec.reset(seed=2)
                self.assertEqual(info["action_mask"].dtype, np.int8)
                self.assertEqual(vec.action_masks().shape, (3, env.action_space.n))
                np.testing.assert_array_equal(vec.action_masks()[0], mask == 1)

    def test_actions_must_be_integers(self):
        env = rookie.make("KRK-v0", render_mode="ansi")
        _, info = env.reset(seed=5)
        a = first_legal(info)
        before = env.render()
        for bad in (2.7, float(a), str(a), True, None, np.float64(a), np.array([1.5]), [a]):
            with self.subTest(action=bad):
                with self.assertRaisesRegex(TypeError, r"expected an integer from 0 to 26"):
                    env.step(bad)
                self.assertEqual(env.render(), before)
        for good in (np.int32(a), np.array(a), np.array([a], dtype=np.int64)):
            env.reset(seed=5)
            self.assertFalse(env.step(good)[4]["illegal_action"])
        vec = rookie.make_vec("KRK-v0", num_envs=2)
        vec.reset(seed=5)
        with self.assertRaisesRegex(TypeError, "actions of dtype float64"):
            vec.step(np.array([0.0, 1.0]))

    def test_seeds_from_0_to_2_64_minus_1(self):
        env = rookie.make("Taxi-v0")
        self.assertTrue(same(env.reset(seed=2 ** 64 - 1)[0], env.reset(seed=np.uint64(2 ** 64 - 1))[0]))
        env.step(0)
        for bad in (2 ** 64, -1, 1.5, "3", True):
            with self.subTest(seed=bad):
                with self.assertRaisesRegex(ValueError, r"seed=.*from 0 to 2\*\*64 - 1"):
                    env.reset(seed=bad)
        self.assertEqual(env.step(0)[4]["steps"], 2)  # the episode went on
        vec = rookie.make_vec("Taxi-v0", num_envs=3)
        with self.assertRaisesRegex(ValueError, "must stay under 2\\*\\*64"):
            vec.reset(seed=2 ** 64 - 2)
        obs, _ = vec.reset(seed=[5, 2 ** 64 - 1, None])
        self.assertTrue(same(obs[:2], [env.reset(seed=5)[0], env.reset(seed=2 ** 64 - 1)[0]]))
        with self.assertRaisesRegex(ValueError, "2 seeds for 3 environments"):
            vec.reset(seed=[1, 2])

    def test_render_modes(self):
        self.assertEqual(rookie.RookieEnv.metadata["render_modes"], ["ansi"])
        for mode in ("rgb_array", "human"):  # TypeError: SB3 then makes it without one
            with self.assertRaisesRegex(TypeError, f"render_mode='{mode}'.*expected None or 'ansi'"):
                rookie.make("Taxi-v0", render_mode=mode)
            with self.assertRaises(TypeError):
                rookie.make_vec("Taxi-v0", num_envs=2, render_mode=mode)
        env = rookie.make("Taxi-v0")
        env.reset(seed=0)
        out = io.StringIO()
        with contextlib.redirect_stdout(out), warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            self.assertIsNone(env.render())
            self.assertIsNone(rookie.make_vec("Taxi-v0", num_envs=2).render())
        self.assertEqual(out.getvalue(), "")
        self.assertEqual(len(caught), 2)
        self.assertIn("render_mode='ansi'", str(caught[0].message))
        env = rookie.make("Taxi-v0", render_mode="ansi")
        env.reset(seed=0)
        self.assertIn("destination", env.render())
        vec = rookie.make_vec("Taxi-v0", num_envs=2, render_mode="ansi")
        vec.reset(seed=0)
        self.assertEqual(vec.render(), (vec.render(0), vec.render(1)))

    def test_copies_and_pickles_play_on_the_same(self):
        for env_id, kw in CONFIGS:
            with self.subTest(env=env_id, **kw):
                env = rookie.make(env_id, render_mode="ansi", **kw)
                rng = np.random.default_rng(1)
                obs, info = env.reset(seed=9)
                for _ in range(3):  # some steps in, some of them unoffered
                    obs, _, terminated, truncated, info = env.step(int(rng.integers(env.action_space.n)))
                    if terminated or truncated:
                        obs, info = env.reset()
                copies = [copy.deepcopy(env), pickle.loads(pickle.dumps(env))]
                for _ in range(60):
                    a = int(rng.integers(env.action_space.n))
                    out = env.step(a)
                    for c in copies:
                        other = c.step(a)
                        self.assertTrue(same(out[0], other[0]))
                        self.assertEqual(out[1:4], other[1:4])
                        self.assertEqual(c.render(), env.render())
                    if out[2] or out[3]:  # then the next start, from the copied generator
                        starts = [e.reset()[0] for e in [env] + copies]
                        self.assertTrue(all(same(starts[0], o) for o in starts[1:]))
        with self.assertRaisesRegex(ValueError, "not a snapshot"):
            rookie.make("Grid-v0")._batch.restore(0, "step 2\nfly\n")

    def test_a_start_from_a_state_id(self):
        for env_id, state, usable in (("Grid-v0", 3 * 25 + 7, 6 * 25 + 6), ("Taxi-v0", 17, 5)):
            env = rookie.make(env_id, render_mode="ansi")
            obs, info = env.reset(seed=1, options={"state": state})
            self.assertEqual(obs, state)
            first = episode(env, 1, 2, options={"state": state})
            self.assertEqual(first[0][0], state)
            self.assertEqual(first, episode(env, 1, 2, options={"state": np.int64(state)}))
            relational = rookie.make(env_id, observation="relational", render_mode="ansi")
            relational.reset(options={"state": state})
            env.reset(options={"state": state})
            self.assertEqual(relational.render(), env.render())
            before = env.render()
            count = env.observation_space.n
            for bad, why in ((count, f"expected a state id from 0 to {count - 1}"), (-1, "from 0"),
                             (usable, "goal|destination"), ("3", "expected an integer state id"),
                             (2.0, "expected an integer state id")):
                with self.subTest(env=env_id, state=bad):
                    with self.assertRaisesRegex(ValueError, why):
                        env.reset(options={"state": bad})
                    self.assertEqual(env.render(), before)
        # Taxi-v3's encoding: ((row * 5 + col) * 5 + passenger) * 4 + destination.
        env = rookie.make("Taxi-v0", render_mode="ansi")
        env.reset(options={"state": ((2 * 5 + 3) * 5 + 4) * 4 + 1})
        self.assertIn("passenger in the taxi, destination G", env.render())


class VectorContract(unittest.TestCase):
    def test_the_vector_api(self):
        for env_id, kw in CONFIGS:
            with self.subTest(env=env_id, **kw):
                vec = rookie.make_vec(env_id, num_envs=4, **kw)
                self.assertEqual(vec.metadata["autoreset_mode"], "next_step")
                obs, info = vec.reset(seed=3)
                self.assertTrue(vec.observation_space.contains(obs))
                self.assertEqual(obs.shape, vec.observation_space.shape)
                self.assertEqual(obs.dtype, vec.observation_space.dtype)
                for _ in range(30):
                    actions = vec.action_space.sample()  # unmasked, as vector learners sample
                    self.assertTrue(vec.action_space.contains(actions))
                    obs, reward, terminated, truncated, info = vec.step(actions)
                    self.assertTrue(vec.observation_space.contains(obs))
                    self.assertEqual((reward.shape, terminated.dtype, truncated.dtype),
                                     ((4,), np.bool_, np.bool_))
                    for key in [k for k in info if not k.startswith("_")]:
                        self.assertEqual(info["_" + key].shape, (4,), key)
                        self.assertEqual(info["_" + key].dtype, np.bool_, key)
                        self.assertEqual(len(info[key]), 4, key)
                self.assertEqual({"action_mask", "steps", "success", "illegal_action"} - set(info),
                                 set())
        with self.assertRaisesRegex(ValueError, "autoreset_mode='disabled'"):
            rookie.make_vec("Grid-v0", num_envs=2, autoreset_mode="disabled")

    def test_vector_starts_and_pickles(self):
        fens = ["8/8/8/8/8/2k5/1R6/K7 w - - 0 1", "8/8/8/8/3k4/8/8/K6R w - - 0 1"]
        vec = rookie.make_vec("KRK-v0", num_envs=2, autoreset_mode="same_step")
        vec.reset(seed=1, options={"fen": fens})
        self.assertEqual([vec.render(0), vec.render(1)], fens)
        with self.assertRaisesRegex(ValueError, "fen 'nonsense'"):
            vec.reset(options={"fen": [fens[0], "nonsense"]})
        self.assertEqual([vec.render(0), vec.render(1)], fens)  # a bad start changes no copy
        with self.assertRaisesRegex(ValueError, "1 starts for 2 environments"):
            vec.reset(options={"fen": fens[:1]})
        rng = np.random.default_rng(0)
        for _ in range(5):
            vec.step(rng.integers(27, size=2))
        twin = pickle.loads(pickle.dumps(vec))
        for _ in range(80):
            actions = rng.integers(27, size=2)
            a, b = vec.step(actions), twin.step(actions)
            self.assertTrue(same(a[0], b[0]))
            for x, y in zip(a[1:4], b[1:4]):
                np.testing.assert_array_equal(x, y)

    def test_the_sb3_adapter_needs_sb3(self):
        if importlib.util.find_spec("stable_baselines3") is None:
            with self.assertRaisesRegex(ImportError, "rookie.sb3 needs stable_baselines3"):
                importlib.import_module("rookie.sb3")
            return
        from rookie.sb3 import RookieVecEnv  # pragma: no cover - SB3 installed by hand
        vec = RookieVecEnv("KRK-v0", num_envs=3)
        vec.seed(0)
        obs = vec.reset()
        self.assertEqual(obs.shape, (3, 26))
        for _ in range(60):
            obs, rewards, dones, infos = vec.step(vec.action_masks().argmax(axis=1))
            for i in np.flatnonzero(dones):
                self.assertIn("terminal_observation", infos[i])
        self.assertEqual(len(vec.env_method("action_masks")), 3)


def digest(kw, seeds=range(5)):
    """A digest of seeded 8x8 episodes with random offered actions: starts, actions, rewards,
    endings, r-states, observations."""
    h = hashlib.sha256()
    env = rookie.make("KRK-v0", render_mode="ansi", **kw)
    for seed in seeds:
        obs, info = env.reset(seed=seed)
        rng = np.random.default_rng(seed)
        h.update(env.render().encode())
        while True:
            a = int(rng.choice(np.flatnonzero(info["action_mask"])))
            obs, r, term, trunc, info = env.step(a)
            h.update(f"{a} {r} {term} {trunc} {info.get('rstate')} {env.render()}".encode())
            h.update(np.asarray(obs).tobytes())
            if term or trunc:
                break
    return h.hexdigest()[:16]


def batch_episode(batch, fen, seed):
    """One episode of a C++ batch of one from a FEN, random offered actions: every step."""
    batch.reset_to(0, fen)
    batch.seed(0, seed)
    rng = np.random.default_rng(seed)
    out = []
    while True:
        a = int(rng.choice(np.flatnonzero(batch.action_mask()[0])))
        batch.step(np.array([a], dtype=np.int64), "off")
        out.append((a, float(batch.reward()[0]), bool(batch.terminated()[0]),
                    bool(batch.truncated()[0]), placement(batch.render(0)),
                    batch.observation()[0].tolist(), batch.action_mask()[0].tolist(),
                    int(batch.keys()[0])))
        if out[-1][2] or out[-1][3]:
            return out


class Boards(unittest.TestCase):
    """KRK-v0 with size=n: sized spaces, the rules, the masks, and n = 8 unchanged."""

    def test_every_size_choice_makes_its_board(self):
        krk_spec = next(d for d in _rookie.domains() if d["gym_id"] == "KRK-v0")
        sizes = [p for p in krk_spec["parameters"] if p["name"] == "size"]
        self.assertEqual(sizes[0]["choices"], [str(n) for n in range(3, 17)])  # the registry's
        self.assertEqual(sizes[0]["default"], "8")
        for n in range(3, 17):
            with self.subTest(n=n):
                board = rookie.make("KRK-v0", size=n, observation="board", render_mode="ansi")
                self.assertEqual(board.observation_space.shape, (3, n, n))
                self.assertEqual(board.action_space.n, 2 * n * n)
                self.assertEqual(krk.board_actions(n), 2 * n * n)
                obs, info = board.reset(seed=n)
                fen = board.render()
                self.assertEqual(pieces_of(fen)[0], n)
                np.testing.assert_array_equal(obs, planes_of(fen))
                self.assertEqual(info["action_mask"].shape, (2 * n * n,))
                relational = rookie.make("KRK-v0", size=n)
                self.assertEqual(relational.observation_space.shape, (26,))
                self.assertEqual(relational.action_space.n, 27)
                self.assertEqual(relational.options["size"], n)

    def play_by_the_rules(self, n, observation, seeds):
        """Episodes with random offered actions against the random defender, each step held to
        the rules through the tablebase's move lists. Returns how the episodes ended."""
        env = rookie.make("KRK-v0", size=n, observation=observation, render_mode="ansi")
        tb = rookie.Tablebase(size=n)
        ended = collections.Counter()
        for seed in seeds:
            obs, info = env.reset(seed=seed)
            rng = np.random.default_rng(seed)
            for move in range(1, 51):
                fen = env.render()
                if observation == "board":
                    np.testing.assert_array_equal(obs, planes_of(fen))
                a = int(rng.choice(np.flatnonzero(info["action_mask"])))
                moves = tb.probe(fen)["moves"]
                # The move played: the action's in the board view; one of the legal ones else.
                if observation == "board":
                    moves = [m for m in moves if m["uci"] == krk.action_move(fen, a)]
                    self.assertEqual(len(moves), 1)
                replies = {}
                for m in moves:
                    if not (m["checkmate"] or m["stalemate"]):
                        for r in tb.probe(after(fen, m["uci"]))["moves"]:
                            replies[placement(after(after(fen, m["uci"]), r["uci"]))] = r
                next_obs, reward, terminated, truncated, info = env.step(a)
                where = f"n={n} seed={seed} move {move}: {fen}"
                if terminated:  # mate, stalemate or the rook taken; the position moved from
                    np.testing.assert_array_equal(next_obs, obs)
                    self.assertFalse(truncated)
                    if info["success"]:
                        self.assertEqual(reward, 1.0)
                        self.assertTrue(any(m["checkmate"] for m in moves), where)
                        ended["mate"] += 1
                    else:
                        self.assertEqual(reward, -1.0)
                        self.assertTrue(any(m["stalemate"] for m in moves)
                                        or any(r["insufficient_material"]
                                               for r in replies.values()), where)
                        ended["draw"] += 1
                    break
                self.assertFalse(info["success"])
                self.assertIn(placement(env.render()), replies, where)
                self.assertFalse(replies[placement(env.render())]["insufficient_material"])
                if observation == "board":
                    self.assertFalse(moves[0]["checkmate"] or moves[0]["stalemate"], where)
                self.assertEqual(truncated, move == 50, where)
                self.assertEqual(reward, -1.0 if move == 50 else 0.0, where)
                self.assertEqual(info["steps"], move)
                obs = next_obs
            else:
                ended["fifty moves"] += 1
        return ended

    def test_episodes_end_as_the_rules_say(self):
        ended = collections.Counter()
        for n, seeds in ((5, range(10)), (12, range(2))):
            for observation in ("board", "relational"):
                with self.subTest(n=n, observation=observation):
                    ended += self.play_by_the_rules(n, observation, seeds)
        self.assertEqual(set(ended), {"mate", "draw", "fifty moves"}, ended)

    def test_the_tablebase_s_moves_mate_in_its_dtm(self):
        # White plays a best move; the optimal defender holds out exactly the DTM, the random
        # one at most that long.
        for n in (3, 5, 12):
            tb = rookie.Tablebase(size=n)
            for defender in ("optimal", "random"):
                env = rookie.make("KRK-v0", size=n, observation="board", defender=defender,
                                  render_mode="ansi")
                for seed in range(3):
                    with self.subTest(n=n, defender=defender, seed=seed):
                        obs, info = env.reset(seed=seed)
                        answer = tb.probe(env.render())
                        if answer["category"] != "win":
                            continue  # a drawn start (the rook en prise)
                        moves = (answer["dtm"] + 1) // 2
                        for step in range(1, moves + 1):
                            best = tb.probe(env.render())["moves"][0]["uci"]
                            obs, reward, terminated, truncated, info = env.step(
                                krk.move_action(env.render(), best))
                            if terminated:
                                break
                        self.assertEqual((reward, terminated, info["success"]), (1.0, True, True))
                        if defender == "optimal":
                            self.assertEqual(info["steps"], moves)

    def test_masks_are_the_legal_moves_and_the_offered_ractions(self):
        for n in (5, 12):
            board = rookie.make("KRK-v0", size=n, observation="board", render_mode="ansi")
            relational = rookie.make("KRK-v0", size=n, render_mode="ansi")
            tb = rookie.Tablebase(size=n)
            for seed in range(2):
                with self.subTest(n=n, seed=seed):
                    for a in check_board_mask(self, board, tb, seed):
                        self.assertLess(a, 2 * n * n)
                    obs, info = relational.reset(seed=seed)
                    fen = relational.render()
                    explained = rookie_json("explain", "--size", str(n), "--quiet", fen)
                    self.assertEqual(info["rstate"], explained["rstate"], fen)
                    self.assertEqual(info["rstate"], krk.rstate_key(obs))
                    offered = [r["applicable"] and len(r["moves"]) > 0
                               for r in explained["ractions"]]
                    self.assertEqual(info["action_mask"].tolist(), offered, fen)
        # The encoding: n^2 * piece + n * rank + file.
        self.assertEqual(krk.move_action("K4/5/2k2/5/1R3 w - - 0 1", "b1b4"), 25 + 5 * 3 + 1)
        self.assertEqual(krk.move_action("K4/5/2k2/5/1R3 w - - 0 1", "a5a4"), 5 * 3)
        fen12 = "K11/12/12/12/12/12/12/12/12/2k9/12/1R10 w - - 0 1"
        self.assertEqual(krk.action_move(fen12, 144 + 12 * 9 + 1), "b1b10")

    def test_the_n_x_n_code_at_8_plays_the_8x8_episodes(self):
        # The same start, the same seed: the n x n domain at n = 8 gives the 8x8 tables'
        # episodes, step by step (observations, masks, rewards, endings, r-states).
        starts = rookie.make("KRK-v0", render_mode="ansi")
        for observation in ("relational", "board"):
            for defender in ("random", "optimal"):
                tables = _rookie.make_krk(1, observation, defender, 8, True)
                general = _rookie.make_krk(1, observation, defender, 8, False)
                for seed in range(10):
                    starts.reset(seed=100 + seed)
                    fen = starts.render()
                    with self.subTest(observation=observation, defender=defender, fen=fen):
                        self.assertEqual(batch_episode(tables, fen, seed),
                                         batch_episode(general, fen, seed))

    def test_the_8x8_episodes_are_unchanged(self):
        # Digests of seeded episodes taken before the n x n boards came to Python (main 95f15d6).
        for kw, expected in (({}, "4c046a9340ba988b"), ({"defender": "optimal"}, "a6ee0e82bd2f9911"),
                             ({"observation": "board"}, "993adc1a062da460"),
                             ({"observation": "board", "defender": "optimal"}, "ffb0d0151e5c76e6")):
            with self.subTest(**kw):
                self.assertEqual(digest(kw), expected)
        self.assertEqual(krk.move_action("8/8/8/8/8/2k5/1R6/K7 w - - 0 1", "b2b8"), 64 + 57)

    def test_a_start_from_a_fen(self):
        env = rookie.make("KRK-v0", size=12, observation="board", render_mode="ansi")
        fen = "K11/12/12/12/12/12/12/12/12/2k9/12/1R10 w - - 0 1"
        obs, info = env.reset(seed=3, options={"fen": fen})
        self.assertEqual(env.render(), fen)
        np.testing.assert_array_equal(obs, planes_of(fen))
        self.assertEqual(info["steps"], 0)
        first = episode_from(env, fen, 3, 1)
        self.assertEqual(first[0][0], planes_of(fen).tolist())
        self.assertEqual(first, episode_from(env, fen, 3, 1))  # the same seed, the same episode
        self.assertNotEqual(first, episode_from(env, fen, 4, 1))
        eight = rookie.make("KRK-v0", render_mode="ansi")
        eight.reset(options={"fen": "8/8/8/8/8/2k5/1R6/K7 w - - 0 1"})
        self.assertEqual(eight.render(), "8/8/8/8/8/2k5/1R6/K7 w - - 0 1")

    def test_bad_sizes_and_starts(self):
        for size in (2, 17, "12", 12.0, True):
            with self.subTest(size=size):
                with self.assertRaisesRegex(ValueError, r"size=.*expected one of 3, 4, 5"):
                    rookie.make("KRK-v0", size=size)
        with self.assertRaisesRegex(ValueError, "size=17: expected 3 to 16"):
            _rookie.make_krk(1, "board", "random", 17)
        env = rookie.make("KRK-v0", size=12, render_mode="ansi")
        env.reset(seed=1)
        before = env.render()
        for fen, why in (("8/8/8/8/8/2k5/1R6/K7 w - - 0 1",
                          r"the board is 8x8; this environment plays on 12x12 \(size=12\)"),
                         ("K4/5/2k2/5/1R3 w - - 0 1", "the board is 5x5"),
                         ("K11/12/12/12/12/12/12/12/12/2k9/12/1R9 w - - 0 1", "fen 'K11"),
                         ("K11/12/12/12/12/12/12/12/12/2k9/12/1R10 b - - 0 1", "white to move"),
                         ("K11/12/12/12/12/12/12/12/12/2k9/12/12 w - - 0 1", "white rook"),
                         ("nonsense", "fen 'nonsense'")):
            with self.subTest(fen=fen):
                with self.assertRaisesRegex(ValueError, why):
                    env.reset(options={"fen": fen})
                self.assertEqual(env.render(), before)  # nothing changed
        with self.assertRaisesRegex(ValueError, "expected a FEN string"):
            env.reset(options={"fen": 12})
        with self.assertRaisesRegex(ValueError, r"unknown options \['start'\] \(only 'fen'"):
            env.reset(options={"start": "x"})
        with self.assertRaisesRegex(ValueError, r"unknown options \['fen'\] \(only 'state'"):
            rookie.make("Grid-v0").reset(options={"fen": "x"})
        env.step(first_legal(env._info()))  # the episode goes on


if __name__ == "__main__":
    unittest.main()
