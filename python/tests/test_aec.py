"""PettingZoo AEC conformance of rookie.aec (two-agent KRK), without PettingZoo: what its
api_test and seed_test check (spaces, observations, masks, agent_selection, rewards, dead steps,
last(), seeds), held to the engine's legal moves by independent routes (KRK-v0's masks and
observations, the tablebase's move lists, the rules written from the FEN), on every board."""

import re
import unittest
import warnings
from collections import defaultdict

import numpy as np

import rookie
from rookie import aec, krk
from support import FILES, rookie_json
from test_envs import after, pieces_of, placement, planes_of

SIZES = tuple(range(3, 17))
VIEWS = ("relational", "board")


# ---- References from the FEN alone -----------------------------------------------------------

def squares_of(fen):
    """(n, {piece: (file, rank)}) of a FEN."""
    n, pieces, _ = pieces_of(fen)
    return n, {p: (FILES.index(sq[0]), int(sq[1:]) - 1) for sq, p in pieces.items()}


def black_relations_of(fen):
    """Black's ten relations (domains/krk/defender.hpp), written from their meanings."""
    n, at = squares_of(fen)
    wk, wr, bk = at["K"], at["R"], at["k"]
    last = n - 1

    def cheb(a, b):
        return max(abs(a[0] - b[0]), abs(a[1] - b[1]))

    edge = min(bk[0], bk[1], last - bk[0], last - bk[1])
    corner = max(min(bk[0], last - bk[0]), min(bk[1], last - bk[1]))
    unconfined = wr[0] == bk[0] or wr[1] == bk[1]

    def extent(r, k):  # the squares on the black king's side of the rook's line
        return r if k < r else last - r

    area = n * n if unconfined else extent(wr[0], bk[0]) * extent(wr[1], bk[1])
    opposition = ((wk[0] == bk[0] and abs(wk[1] - bk[1]) == 2)
                  or (wk[1] == bk[1] and abs(wk[0] - bk[0]) == 2))
    return {"edge_bk_le_0": edge <= 0, "edge_bk_le_1": edge <= 1, "corner_bk_le_1": corner <= 1,
            "d_wr_bk_le_1": cheb(wr, bk) <= 1, "d_wk_wr_le_1": cheb(wk, wr) <= 1,
            "wk_nearer_rook": cheb(wk, wr) < cheb(bk, wr), "opposition": opposition,
            "d_wk_bk_le_2": cheb(wk, bk) <= 2, "line_wr_bk": unconfined, "box_le_12": area <= 12}


STEPS = ((0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1))  # N, then clockwise


def black_action(uci):
    """Black's action of a king move in UCI ("c3d4"): the index of its step."""
    a, b = re.fullmatch(r"([a-p]\d+)([a-p]\d+)", uci).groups()
    f0, r0 = FILES.index(a[0]), int(a[1:])
    f1, r1 = FILES.index(b[0]), int(b[1:])
    return STEPS.index((f1 - f0, r1 - r0))


def black_move(fen, action):
    """The UCI move of black's action in a black-to-move FEN."""
    _, at = squares_of(fen)
    f, r = at["k"]
    df, dr = STEPS[action]
    return f"{FILES[f]}{r + 1}{FILES[f + df]}{r + 1 + dr}"


def legal_black_actions(tb, fen):
    return sorted(black_action(m["uci"]) for m in tb.probe(fen)["moves"])


def with_black_to_move(fen):
    parts = fen.split()
    parts[1] = "b"
    return " ".join(parts)


# ---- Playing ---------------------------------------------------------------------------------

def sample(env, agent, obs, rng):
    return int(rng.choice(np.flatnonzero(obs["action_mask"])))


def play(test, env, seed, rng_seed, checks=None, limit=1000):
    """One episode with random masked actions, checked at every call as PettingZoo's api_test
    does. Returns the record: per agent turn (agent, obs, cumulative reward, terminated,
    truncated, info, action, rewards after the step, render)."""
    rng = np.random.default_rng(rng_seed)
    env.reset(seed=seed)
    record, accumulated, finished = [], defaultdict(float), set()
    expected = "white"
    for agent in env.agent_iter(limit):
        test.assertNotIn(agent, finished, "agents cannot come back")
        obs, reward, terminated, truncated, info = env.last()
        test.assertEqual(env.last(observe=False)[0], None)
        test.assertIsInstance(terminated, bool)
        test.assertIsInstance(truncated, bool)
        test.assertEqual((terminated, truncated, info),
                         (env.terminations[agent], env.truncations[agent], env.infos[agent]))
        test.assertEqual(reward, accumulated[agent], "last()'s reward is the accumulated one")
        accumulated[agent] = 0.0
        check_observation(test, env, agent, obs)
        other = "black" if agent == "white" else "white"
        if other in env.agents:
            test.assertFalse(env.observe(other)["action_mask"].any(), "only the mover has moves")
        if terminated or truncated:
            test.assertFalse(obs["action_mask"].any(), "no moves once the game is over")
            action = None
            finished.add(agent)
        else:
            test.assertEqual(agent, expected, "white and black alternate")
            expected = other
            action = sample(env, agent, obs, rng)
            if checks:
                checks(env, agent, obs)
        test.assertIsNone(env.step(action), "step() returns nothing")
        rewards = dict(env.rewards)
        test.assertEqual(sum(rewards.values()), 0.0, "zero-sum")
        for a, r in rewards.items():
            accumulated[a] += r
        for d in (env.rewards, env._cumulative_rewards, env.terminations, env.truncations,
                  env.infos):
            test.assertEqual(set(d), set(env.agents))
        test.assertEqual(env.num_agents, len(env.agents))
        record.append((agent, {k: v.tolist() for k, v in obs.items()}, reward, terminated,
                       truncated, info, action, rewards,
                       env.render() if env.render_mode else None))
    test.assertEqual(env.agents, [], "the episode ends with every agent's dead step")
    test.assertEqual(finished, {"white", "black"})
    return record


def check_observation(test, env, agent, obs):
    space = env.observation_space(agent)
    test.assertTrue(space.contains(obs), obs)
    test.assertEqual(set(obs), {"observation", "action_mask"})
    test.assertEqual(obs["observation"].dtype, space["observation"].dtype)
    test.assertEqual(obs["action_mask"].dtype, np.int8)
    test.assertEqual(obs["action_mask"].shape, (env.action_space(agent).n,))


def ending_of(record):
    """The last live step's rewards and how the game ended."""
    live = [r for r in record if r[6] is not None]
    return live[-1][7], record[-1][5].get("ending")


class Api(unittest.TestCase):
    def test_spaces_and_metadata_on_every_board(self):
        for n in SIZES:
            for view in VIEWS:
                with self.subTest(n=n, view=view):
                    env = aec.env(size=n, observation=view)
                    self.assertEqual(env.possible_agents, ["white", "black"])
                    white, black = (env.action_space(a).n for a in ("white", "black"))
                    self.assertEqual(white, 27 if view == "relational" else 2 * n * n)
                    self.assertEqual(black, 8)
                    shapes = [env.observation_space(a)["observation"].shape
                              for a in ("white", "black")]
                    self.assertEqual(shapes, [(26,), (10,)] if view == "relational"
                                     else [(3, n, n), (3, n, n)])
                    for a in env.possible_agents:  # the same objects each call (space seeding)
                        self.assertIs(env.observation_space(a), env.observation_space(a))
                        self.assertIs(env.action_space(a), env.action_space(a))
        env = aec.env()
        self.assertEqual(env.metadata["name"], "rookie_krk_v0")
        self.assertEqual(env.metadata["render_modes"], ["ansi"])
        self.assertIs(env.metadata["is_parallelizable"], False)
        self.assertEqual(str(env), "rookie_krk_v0")
        self.assertIs(env.unwrapped, env)
        self.assertEqual(aec.BLACK_RELATIONS, tuple(black_relations_of(
            "K4/5/2k2/5/1R3 b - - 0 1")))
        if aec.HAVE_PETTINGZOO:  # pragma: no cover
            import pettingzoo

            self.assertIsInstance(env, pettingzoo.AECEnv)

    def test_reset_state(self):
        env = aec.env(render_mode="ansi")
        env.reset(seed=4)
        self.assertEqual(env.agents, ["white", "black"])
        self.assertEqual(env.agent_selection, "white")
        self.assertEqual(env.num_agents, 2)
        self.assertEqual(env.max_num_agents, 2)
        self.assertFalse(any(env.terminations.values()) or any(env.truncations.values()))
        self.assertEqual(env.rewards, {"white": 0.0, "black": 0.0})
        self.assertEqual(env._cumulative_rewards, {"white": 0.0, "black": 0.0})
        self.assertEqual(env.infos["white"]["steps"], 0)
        self.assertTrue(env.render().endswith(" w - - 0 1"))

    def test_episodes_keep_the_contract_on_every_board(self):
        endings = set()
        for n in SIZES:
            for view in VIEWS:
                with self.subTest(n=n, view=view):
                    record = play(self, aec.env(size=n, observation=view), seed=n, rng_seed=1)
                    rewards, ending = ending_of(record)
                    self.assertIn(ending, aec.ENDINGS)
                    endings.add(ending)
                    white = {"mate": 1.0}.get(ending, -1.0)
                    self.assertEqual(rewards, {"white": white, "black": -white})
                    last_two = record[-2:]
                    self.assertEqual({r[0] for r in last_two}, {"white", "black"})
                    for agent, obs, reward, terminated, truncated, info, *_ in last_two:
                        self.assertEqual(reward, white if agent == "white" else -white)
                        self.assertEqual((terminated, truncated),
                                         (ending != "fifty-move rule",
                                          ending == "fifty-move rule"))
                        self.assertEqual(info["ending"], ending)
        self.assertGreaterEqual(len(endings), 2, endings)

    def test_rewards_are_krk_v0s_for_white(self):
        # Over many random games: white's return is +1 for a mate, -1 for every draw, and black's
        # its negative; the endings seen include a mate, the rook taken and the fifty-move rule.
        env = aec.env(size=4)
        seen = set()
        for seed in range(60):
            record = play(self, env, seed=seed, rng_seed=seed)
            returns = defaultdict(float)
            for agent, *_, rewards, _ in record:
                for a, r in rewards.items():
                    returns[a] += r
            _, ending = ending_of(record)
            seen.add(ending)
            self.assertEqual(returns["white"], 1.0 if ending == "mate" else -1.0)
            self.assertEqual(returns["black"], -returns["white"])
        self.assertLessEqual({"mate", "rook taken", "fifty-move rule"}, seen)


class Masks(unittest.TestCase):
    def test_masks_and_views_against_krk_v0_and_the_tablebase(self):
        # White's mask and view against KRK-v0's from the same FEN (the domain's and, on 8x8, the
        # precomputed tables' code); black's mask against the tablebase's move list; black's
        # relations against their definitions; the board planes against the FEN.
        for n in (3, 5, 8, 12, 16):
            tb = rookie.Tablebase(size=n)
            for view in VIEWS:
                single = rookie.make("KRK-v0", size=n, observation=view)

                def checks(env, agent, obs, view=view, tb=tb, single=single):
                    fen = env.render()
                    if view == "board":
                        np.testing.assert_array_equal(obs["observation"], planes_of(fen))
                    if agent == "white":
                        kobs, kinfo = single.reset(options={"fen": fen})
                        np.testing.assert_array_equal(obs["observation"], kobs)
                        np.testing.assert_array_equal(obs["action_mask"], kinfo["action_mask"])
                        if view == "relational":
                            self.assertEqual(env.infos["white"]["rstate"], kinfo["rstate"])
                        else:
                            legal = sorted(krk.move_action(fen, m["uci"])
                                           for m in tb.probe(fen)["moves"])
                            self.assertEqual(np.flatnonzero(obs["action_mask"]).tolist(), legal)
                    else:
                        self.assertEqual(np.flatnonzero(obs["action_mask"]).tolist(),
                                         legal_black_actions(tb, fen), fen)
                        if view == "relational":
                            expected = list(black_relations_of(fen).values())
                            self.assertEqual(obs["observation"].astype(bool).tolist(), expected,
                                             fen)
                            bits = sum(1 << i for i, b in enumerate(expected) if b)
                            self.assertEqual(env.infos["black"]["rstate"], bits)

                for seed in range(3):
                    with self.subTest(n=n, view=view, seed=seed):
                        play(self, aec.env(size=n, observation=view, render_mode="ansi"),
                             seed=seed, rng_seed=seed, checks=checks)

    def test_moves_played_are_the_actions(self):
        # Board view: white's action is its encoded move and black's the king step; relational
        # view: white's move is one of the r-action's moves (`rookie explain`).
        tb = rookie.Tablebase(size=6)
        env = aec.env(size=6, observation="board", render_mode="ansi")
        env.reset(seed=5)
        rng = np.random.default_rng(0)
        for _ in range(20):
            if env.terminations["white"] or env.truncations["white"]:
                break
            fen, agent = env.render(), env.agent_selection
            a = sample(env, agent, env.observe(agent), rng)
            uci = krk.action_move(fen, a) if agent == "white" else black_move(fen, a)
            self.assertIn(uci, [m["uci"] for m in tb.probe(fen)["moves"]])
            env.step(a)
            if env.agents and not env.terminations["white"]:
                self.assertEqual(placement(env.render()), placement(after(fen, uci)))
        for n in (5, 8):
            env = aec.env(size=n, render_mode="ansi")
            for seed in range(2):
                env.reset(seed=seed)
                fen = env.render()
                explained = rookie_json("explain", "--size", str(n), "--quiet", fen)
                a = sample(env, "white", env.observe("white"), rng)
                env.step(a)
                played = [m["uci"] for m in explained["ractions"][a]["moves"]
                          if placement(after(fen, m["uci"])) == placement(env.render())]
                self.assertEqual(len(played), 1, (fen, a, env.render()))


class Endings(unittest.TestCase):
    def find(self, n, want, seeds=range(5000)):
        """A start on the n x n board with a white move whose result `want` accepts (a probe
        of the move), and that move."""
        starts = rookie.make("KRK-v0", size=n, render_mode="ansi")
        tb = rookie.Tablebase(size=n)
        for seed in seeds:
            starts.reset(seed=seed)
            fen = starts.render()
            for m in tb.probe(fen)["moves"]:
                if want(tb, fen, m):
                    return fen, m["uci"]
        raise AssertionError("no such start")

    def test_mate_and_stalemate_end_after_whites_move(self):
        for n in (4, 8):
            for kind, white in (("checkmate", 1.0), ("stalemate", -1.0)):
                with self.subTest(n=n, kind=kind):
                    fen, uci = self.find(n, lambda tb, fen, m, kind=kind: m[kind])
                    env = aec.env(size=n, observation="board", render_mode="ansi")
                    env.reset(options={"fen": fen})
                    env.step(krk.move_action(fen, uci))
                    self.assertEqual(env.rewards, {"white": white, "black": -white})
                    self.assertEqual(env.terminations, {"white": True, "black": True})
                    self.assertEqual(env.truncations, {"white": False, "black": False})
                    self.assertEqual(env.infos["white"]["ending"],
                                     "mate" if kind == "checkmate" else "stalemate")
                    # White observes the position it moved from (KRK-v0's rule), black the end.
                    np.testing.assert_array_equal(env.observe("white")["observation"],
                                                  planes_of(fen))
                    np.testing.assert_array_equal(env.observe("black")["observation"],
                                                  planes_of(after(fen, uci)))
                    self.assertEqual(env.agent_selection, "black")
                    obs, reward, terminated, truncated, info = env.last()
                    self.assertEqual((reward, terminated), (-white, True))
                    env.step(None)  # black's dead step, then white's
                    self.assertEqual(env.agents, ["white"])
                    self.assertEqual(env.last()[1], white)
                    env.step(None)
                    self.assertEqual(env.agents, [])
                    with self.assertRaisesRegex(RuntimeError, "call reset"):
                        env.step(None)

    def test_the_rook_taken_ends_after_blacks_move(self):
        def hangs(tb, fen, m):
            return not m["checkmate"] and not m["stalemate"] and any(
                r["insufficient_material"] for r in tb.probe(after(fen, m["uci"]))["moves"])

        # The board view, where white's action is the move itself (the ending is the game's,
        # the same in both views).
        for n in (5, 8):
            fen, uci = self.find(n, hangs)
            tb = rookie.Tablebase(size=n)
            env = aec.env(size=n, observation="board", render_mode="ansi")
            env.reset(options={"fen": fen})
            white_view = env.observe("white")["observation"]
            env.step(krk.move_action(fen, uci))
            black_fen = env.render()
            take = next(m["uci"] for m in tb.probe(black_fen)["moves"]
                        if m["insufficient_material"])
            env.step(black_action(take))
            self.assertEqual(env.rewards, {"white": -1.0, "black": 1.0})
            self.assertEqual(env.terminations, {"white": True, "black": True})
            self.assertEqual(env.infos["black"]["ending"], "rook taken")
            self.assertEqual(env.agent_selection, "white")
            np.testing.assert_array_equal(env.observe("white")["observation"], white_view)
            self.assertIn("k", env.render().split()[0])
            self.assertNotIn("R", env.render().split()[0])

    def test_the_fifty_move_rule_truncates_after_blacks_reply(self):
        # White plays its slowest winning move, so it neither mates nor loses the rook; black its
        # first legal step.
        env = aec.env(observation="board", render_mode="ansi")
        tb = rookie.Tablebase()
        env.reset(seed=11)
        for move in range(1, 51):
            fen = env.render()
            winning = [m for m in tb.probe(fen)["moves"]
                       if m["category"] == "loss" and not m["checkmate"]]
            env.step(krk.move_action(fen, min(winning, key=lambda m: m["dtm"])["uci"]))
            self.assertFalse(env.truncations["white"] or env.terminations["white"])
            self.assertEqual(env.infos["black"]["steps"], move)
            env.step(int(np.flatnonzero(env.observe("black")["action_mask"])[0]))
            self.assertEqual(env.truncations["white"], move == 50, move)
            self.assertFalse(env.terminations["white"])
        self.assertEqual(env.rewards, {"white": -1.0, "black": 1.0})
        self.assertEqual(env.truncations, {"white": True, "black": True})
        self.assertEqual(env.infos["white"]["ending"], "fifty-move rule")
        self.assertEqual(env.agent_selection, "white")
        np.testing.assert_array_equal(env.observe("white")["observation"], planes_of(env.render()))


class Seeds(unittest.TestCase):
    def test_an_episode_replays_from_its_seed(self):
        for n, view in ((8, "relational"), (8, "board"), (5, "relational"), (13, "board")):
            with self.subTest(n=n, view=view):
                env = aec.env(size=n, observation=view, render_mode="ansi")
                record = play(self, env, seed=2024, rng_seed=7)
                actions = [r[6] for r in record]
                # Replayed from the seed in a fresh environment: the same observations, rewards,
                # endings, infos and positions at every turn.
                again = aec.env(size=n, observation=view, render_mode="ansi")
                again.reset(seed=2024)
                replay = []
                for agent, action in zip(again.agent_iter(), actions):
                    obs, reward, terminated, truncated, info = again.last()
                    again.step(action)
                    replay.append((agent, {k: v.tolist() for k, v in obs.items()}, reward,
                                   terminated, truncated, info, action, dict(again.rewards),
                                   again.render()))
                self.assertEqual(replay, record)
                self.assertEqual(again.agents, [])
                self.assertNotEqual(play(self, env, seed=2025, rng_seed=7), record)

    def test_the_start_is_krk_v0s_start_for_the_seed(self):
        for n in (3, 8, 12):
            single = rookie.make("KRK-v0", size=n, render_mode="ansi")
            env = aec.env(size=n, render_mode="ansi")
            starts = set()
            for seed in (0, 1, 2, 99, 2 ** 64 - 1):
                single.reset(seed=seed)
                env.reset(seed=seed)
                self.assertEqual(placement(env.render()), placement(single.render()))
                starts.add(env.render())
                single.reset()  # without a seed: each continues its generator
                env.reset()
                self.assertEqual(placement(env.render()), placement(single.render()))
            self.assertGreater(len(starts), 1)

    def test_relational_moves_are_drawn_from_the_seed(self):
        # The same r-actions played from the same start under the same seed give the same moves.
        env = aec.env(render_mode="ansi")
        runs = []
        for _ in range(2):
            env.reset(seed=3)
            positions = []
            for _ in range(10):
                agent = env.agent_selection
                env.step(int(np.flatnonzero(env.observe(agent)["action_mask"])[-1]))
                positions.append(env.render())
                if not env.agents or env.terminations[env.agent_selection]:
                    break
            runs.append(positions)
        self.assertEqual(runs[0], runs[1])


class BadInput(unittest.TestCase):
    def test_actions(self):
        env = aec.env(render_mode="ansi")
        with self.assertRaisesRegex(RuntimeError, "call reset"):
            env.step(0)
        env.reset(seed=1)
        before = env.render()
        for action in (27, -1, 10 ** 6):
            with self.assertRaisesRegex(ValueError, r"out of range: white's action space is "
                                                    r"Discrete\(27\)"):
                env.step(action)
        for action in (2.5, "3", True, np.array([1, 2])):
            with self.assertRaises(TypeError):
                env.step(action)
        with self.assertRaisesRegex(ValueError, "None is the dead step, but white is to move"):
            env.step(None)
        self.assertEqual((env.render(), env.agent_selection), (before, "white"))
        env.step(np.int32(np.flatnonzero(env.observe("white")["action_mask"])[0]))
        with self.assertRaisesRegex(ValueError, r"Discrete\(8\)"):
            env.step(8)
        env.step(np.array(np.flatnonzero(env.observe("black")["action_mask"])[0]))
        self.assertEqual(env.agent_selection, "white")
        with self.assertRaisesRegex(ValueError, "unknown agent 'red'"):
            env.observe("red")
        with self.assertRaisesRegex(ValueError, "unknown agent"):
            env.action_space(0)

    def test_actions_outside_the_mask(self):
        for n, agent in ((8, "white"), (8, "black"), (5, "black")):
            with self.subTest(n=n, agent=agent):
                raising = aec.env(size=n, illegal_action="raise", render_mode="ansi")
                ending = aec.env(size=n, render_mode="ansi")
                for env in (raising, ending):
                    for seed in range(100):
                        env.reset(seed=seed)
                        if agent == "black":
                            env.step(int(np.flatnonzero(env.observe("white")["action_mask"])[0]))
                        if env.agents and not env.terminations["white"] and \
                                not env.observe(agent)["action_mask"].all():
                            break
                masked = int(np.flatnonzero(raising.observe(agent)["action_mask"] == 0)[0])
                before = raising.render()
                with self.assertRaisesRegex(ValueError, f"action {masked} is not offered to "
                                                        f"{agent} here"):
                    raising.step(masked)
                self.assertEqual((raising.render(), raising.agent_selection), (before, agent))
                masked = int(np.flatnonzero(ending.observe(agent)["action_mask"] == 0)[0])
                before = ending.render()
                ending.step(masked)
                penalty = {agent: -1.0, "white" if agent == "black" else "black": 1.0}
                self.assertEqual(ending.rewards, penalty)
                self.assertEqual(ending.terminations, {"white": True, "black": True})
                self.assertEqual(ending.render(), before, "nothing moves")
                for a in ("white", "black"):
                    self.assertEqual(ending.infos[a]["ending"], "illegal action")
                    self.assertTrue(ending.infos[a]["illegal_action"])
                    self.assertFalse(ending.observe(a)["action_mask"].any())
                with self.assertRaisesRegex(ValueError, "is done; its only action is None"):
                    ending.step(0)
                ending.step(None)
                ending.step(None)
                self.assertEqual(ending.agents, [])

    def test_seeds_options_and_settings(self):
        env = aec.env(size=12, render_mode="ansi")
        env.reset(seed=1)
        before = env.render()
        for seed in (-1, 2 ** 64, 1.5, "3", True):
            with self.subTest(seed=seed):
                with self.assertRaisesRegex(ValueError, r"seed=.*expected None or an integer "
                                                        r"from 0 to 2\*\*64 - 1"):
                    env.reset(seed=seed)
                self.assertEqual(env.render(), before)
        for fen, why in (("8/8/8/8/8/2k5/1R6/K7 w - - 0 1", r"the board is 8x8; this environment "
                                                           r"plays on 12x12 \(size=12\)"),
                         ("K11/12/12/12/12/12/12/12/12/2k9/12/1R10 b - - 0 1", "white to move"),
                         ("K11/12/12/12/12/12/12/12/12/2k9/12/12 w - - 0 1", "white rook"),
                         ("nonsense", "fen 'nonsense'"), (12, "expected a FEN string")):
            with self.subTest(fen=fen):
                with self.assertRaisesRegex(ValueError, why):
                    env.reset(options={"fen": fen})
                self.assertEqual(env.render(), before)
        with self.assertRaisesRegex(ValueError, "options=.*expected None or a dict"):
            env.reset(options="fen")
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            env.reset(seed=0, options={"options": 1})  # as PettingZoo's api_test resets
        self.assertIn("options ['options'] ignored (only 'fen' is taken)",
                      str(caught[0].message))
        fen = "K11/12/12/12/12/12/12/12/12/2k9/12/1R10 w - - 0 1"
        env.reset(options={"fen": fen})
        self.assertEqual(env.render(), fen)
        for kw, why in (({"size": 17}, "size=17: expected one of 3, 4"),
                        ({"size": "8"}, "size='8'"), ({"size": 8.0}, "size=8.0"),
                        ({"observation": "pixels"}, "observation='pixels'"),
                        ({"illegal_action": "penalty"}, "illegal_action='penalty': expected one "
                                                        "of 'terminate', 'raise'")):
            with self.subTest(**kw):
                with self.assertRaisesRegex(ValueError, why):
                    aec.env(**kw)
        with self.assertRaisesRegex(TypeError, "render_mode='human'"):
            aec.env(render_mode="human")
        with self.assertRaises(TypeError):
            aec.env(colour="white")
        quiet = aec.env()
        quiet.reset(seed=0)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            self.assertIsNone(quiet.render())
        if not rookie.spaces.HAVE_GYMNASIUM:
            self.assertIn("without a render mode", str(caught[0].message))
        quiet.close()


if __name__ == "__main__":
    unittest.main()
