"""A deep-RL baseline for KRK: DQN on the board or the relational observation (docs/python.md).

    /usr/bin/python3 -m rookie.dqn --games 1000 --seed 3 --json
    /usr/bin/python3 -m rookie.dqn --tuned --view relational --at 5000,20000,100000 --seed 101

Learns from played games only, on KRK-v0: on the board view (3 x 8 x 8 piece planes, 128
encoded moves, the legal-move mask) or on the relational one (the 26 relation bits, the 27
r-actions, the mask of those offered). Double DQN with a target network, a replay buffer,
n-step returns, Huber loss and Adam, epsilon-greedy over the offered actions, a chosen number of
gradient steps per transition (the replay ratio). The rewards are the environment's (+1 mate,
-1 a draw: stalemate, the rook taken or the fifty-move rule, 0 otherwise); a step that ends the
game, the fifty-move rule included, is not bootstrapped.

Without --tuned the settings are the first, untuned baseline's (method ``dqn``, board view
only); --tuned takes the settings chosen on development seeds 2001-2003 (TUNED
below, docs/python.md says how), method ``dqn-tuned/VIEW``; a flag given beside it overrides
one setting, and the run is then method ``dqn-custom/VIEW``.

At the checkpoints the greedy policy is evaluated exactly over all 175,168 starts (the
relational view's as an r-space policy, read once per r-state); that time is not counted in
the learning time, the process's CPU seconds. The last line (--json) is the run as JSON; the run is stored in the database
(--db, else $ROOKIE_DB, else rookie.db) unless --no-store, for ``rookie report``.
"""

import argparse
import copy
import json
import os
import sys
import time

import numpy as np

from . import _rookie
from . import envs
from . import krk

# The first baseline's settings (method "dqn"): one gradient step per 8 transitions.
DEFAULTS = {"hidden": 128, "layers": 2, "envs": 8, "batch": 64, "lr": 5e-4, "gamma": 0.95,
            "buffer": 50_000, "target_every": 500, "epsilon_games": 0.5, "epsilon_until": 0,
            "replay_ratio": 0.125, "n_step": 1, "features": "bits"}

# Chosen on the relational view on development seeds 2001-2003 by bench/dqn_tune.py's rule (the
# lowest mean exact figure at 5,000, 10,000 and 20,000 games) among 6 settings: 3-step returns
# and epsilon falling over the first 2,500 games, the rest as the first settings. The board view
# takes the same settings: it was not tuned on its own (docs/python.md, "The DQN, tuned").
TUNED = {
    "relational": dict(DEFAULTS, n_step=3, epsilon_until=2500),
    "board": dict(DEFAULTS, n_step=3, epsilon_until=2500),
}

SETTINGS = tuple(DEFAULTS)


def _parser():
    p = argparse.ArgumentParser(prog="python3 -m rookie.dqn", description=__doc__.split("\n")[0])
    p.add_argument("--games", type=int, default=None,
                   help="games to learn from (default 1000, or the last of --at)")
    p.add_argument("--at", default=None,
                   help="comma-separated game counts to evaluate at (instead of --checkpoints)")
    p.add_argument("--seed", type=int, default=1, help="seed of the network, the games and "
                   "the exploration (default 1)")
    p.add_argument("--view", choices=("board", "relational"), default="board",
                   help="the observation and actions learned over (default board)")
    p.add_argument("--tuned", action="store_true",
                   help="the settings chosen on development seeds for the view")
    p.add_argument("--defender", choices=("random", "optimal"), default="random",
                   help="black's play, in learning and in the exact evaluation (default random)")
    p.add_argument("--checkpoints", type=int, default=4,
                   help="exact evaluations, evenly spaced, the last after the last game (default 4)")
    p.add_argument("--hidden", type=int, help="width of the hidden layers (default 128)")
    p.add_argument("--layers", type=int, help="hidden layers (default 2)")
    p.add_argument("--envs", type=int, help="games played at once (default 8)")
    p.add_argument("--batch", type=int, help="replay minibatch (default 64)")
    p.add_argument("--lr", type=float, help="Adam's learning rate (default 5e-4)")
    p.add_argument("--gamma", type=float, help="discount (default 0.95)")
    p.add_argument("--buffer", type=int, help="replay buffer size (default 50000)")
    p.add_argument("--target-every", type=int,
                   help="gradient steps between target-network copies (default 500)")
    p.add_argument("--epsilon-games", type=float,
                   help="share of the games over which epsilon falls from 1 to 0.05 (default 0.5)")
    p.add_argument("--epsilon-until", type=int,
                   help="games over which epsilon falls from 1 to 0.05, whatever --games "
                   "(default 0: --epsilon-games of them)")
    p.add_argument("--replay-ratio", type=float,
                   help="gradient steps per transition played (default 0.125)")
    p.add_argument("--n-step", type=int, help="steps of the returns learned from (default 1)")
    p.add_argument("--features", choices=("bits", "onehot"),
                   help="the relational view's network inputs: the 26 relation bits (default), "
                   "or one unit per r-state (a table: no generalisation across r-states)")
    p.add_argument("--threads", type=int, default=0, help="torch threads (0: torch's default)")
    p.add_argument("--db", default=None, help="database to store the run in")
    p.add_argument("--name", default=None,
                   help="the run's name (default dqn-DEFENDER-sSEED, dqn-tuned-VIEW-sSEED)")
    p.add_argument("--no-store", action="store_true", help="do not store the run")
    p.add_argument("--json", action="store_true", help="end with the run as one JSON line")
    return p


def _resolve(args):
    """Fills the settings in from --tuned or the defaults, and names the method."""
    base = TUNED[args.view] if args.tuned else DEFAULTS
    for k in SETTINGS:
        if getattr(args, k) is None:
            setattr(args, k, base[k])
    same = all(getattr(args, k) == base[k] for k in SETTINGS)  # a flag may repeat a setting
    if args.tuned and same:
        args.method = f"dqn-tuned/{args.view}"
    elif not args.tuned and same and args.view == "board":
        args.method = "dqn"
    else:
        args.method = f"dqn-custom/{args.view}"
    if args.at is not None:
        try:
            marks = sorted({int(g) for g in args.at.split(",")})
        except ValueError:
            raise SystemExit(f"rookie.dqn: --at {args.at!r}: expected game counts, "
                             "comma-separated") from None
        if not marks or marks[0] < 1:
            raise SystemExit(f"rookie.dqn: --at {args.at!r}: game counts must be at least 1")
        if args.games is not None and args.games != marks[-1]:
            raise SystemExit("rookie.dqn: --games must be the last of --at (or left out)")
        args.games = marks[-1]
        args.marks = marks
    else:
        args.games = 1000 if args.games is None else args.games
        args.marks = None


def _check(args):
    for name in ("games", "checkpoints", "hidden", "layers", "envs", "batch", "buffer",
                 "target_every", "n_step"):
        if getattr(args, name) < 1:
            raise SystemExit(f"rookie.dqn: --{name.replace('_', '-')} must be at least 1")
    if args.seed < 0:
        raise SystemExit("rookie.dqn: --seed must be non-negative")
    if not 0 < args.gamma <= 1 or not args.lr > 0 or not 0 < args.epsilon_games <= 1:
        raise SystemExit("rookie.dqn: --gamma and --epsilon-games must be in (0, 1], --lr > 0")
    if args.epsilon_until < 0:
        raise SystemExit("rookie.dqn: --epsilon-until must be non-negative")
    if args.features == "onehot" and args.view != "relational":
        raise SystemExit("rookie.dqn: --features onehot needs --view relational")
    if not args.replay_ratio > 0:
        raise SystemExit("rookie.dqn: --replay-ratio must be positive")
    if args.marks is None and args.checkpoints > args.games:
        raise SystemExit("rookie.dqn: --checkpoints cannot exceed --games")


def greedy_actions(net, observations, masks, torch, chunk=8192):
    """The offered action of highest Q for each row (observations N x ... , flattened)."""
    out = np.empty(len(observations), dtype=np.int64)
    with torch.no_grad():
        for i in range(0, len(observations), chunk):
            rows = observations[i:i + chunk]
            x = torch.from_numpy(rows.reshape(len(rows), -1).astype(np.float32))
            q = net(x).numpy()
            q[~masks[i:i + chunk]] = -np.inf
            out[i:i + chunk] = q.argmax(axis=1)
    return out


class Inputs:
    """The network's inputs from a batch of observations: the flattened board planes or
    relation bits, or with features "onehot" one unit per r-state of the 8x8 board (every
    r-state white can meet is one of the starts'), which makes the network a table."""

    def __init__(self, features, width):
        self.keys = np.unique(krk.positions()["rstate"]) if features == "onehot" else None
        self.width = width if self.keys is None else len(self.keys)

    def __call__(self, obs):
        flat = obs.reshape(len(obs), -1)
        if self.keys is None:
            return flat
        key = (flat.astype(np.int64) << np.arange(flat.shape[1], dtype=np.int64)).sum(axis=1)
        out = np.zeros((len(flat), self.width), np.uint8)
        out[np.arange(len(flat)), np.searchsorted(self.keys, key)] = 1
        return out


def evaluate(net, view, defender, torch, inputs=None):
    """The greedy policy's exact figures over every start (rookie eval --json's fields)."""
    start = krk.positions()
    if view == "board":
        greedy = greedy_actions(net, start["observation"], start["action_mask"], torch)
        return krk.evaluate_positions(greedy, defender)
    keys, first = np.unique(start["rstate"], return_index=True)
    rows = start["relations"][first]
    greedy = greedy_actions(net, inputs(rows) if inputs else rows, start["raction_mask"][first],
                            torch)
    return krk.evaluate_rspace(dict(zip(keys.tolist(), greedy.tolist())), defender)


def play(net, games, seed, defender, torch=None):
    """How `games` played games end (random starts from `seed`, the fifty-move rule on) under
    the greedy policy of a board-view `net`, or uniformly random legal moves when net is None:
    the shares that end in mate, in a draw by the game (stalemate, the rook taken) and by the
    fifty-move rule."""
    copies = min(games, 100)
    vec = envs.make_vec("KRK-v0", num_envs=copies, observation="board", defender=defender,
                        autoreset_mode="same_step")
    obs, info = vec.reset(seed=seed)
    rng = np.random.default_rng(seed)
    ended = 0
    counts = {"mate": 0, "draw": 0, "fifty_move": 0}
    while ended < games:
        mask = vec.action_masks()
        if net is None:
            actions = np.array([rng.choice(np.flatnonzero(m)) for m in mask])
        else:
            actions = greedy_actions(net, obs, mask, torch)
        obs, reward, terminated, truncated, info = vec.step(actions)
        take = np.flatnonzero(terminated | truncated)[:games - ended]
        if take.size == 0:
            continue
        success = info["final_info"]["success"]  # the ended games' (same-step autoreset)
        counts["mate"] += int(success[take].sum())
        counts["draw"] += int((terminated[take] & ~success[take]).sum())
        counts["fifty_move"] += int(truncated[take].sum())
        ended += len(take)
    return {k: v / games for k, v in counts.items()}


class Replay:
    """A ring of n-step transitions: the observation, the action, the discounted return of up
    to n rewards, the observation n steps on with its mask, and the discount of its bootstrap
    (gamma^n, 0 where the game ended within the n steps)."""

    def __init__(self, size, width, actions):
        self.obs = np.zeros((size, width), np.uint8)
        self.next = np.zeros((size, width), np.uint8)
        self.next_mask = np.zeros((size, actions), bool)
        self.action = np.zeros(size, np.int64)
        self.ret = np.zeros(size, np.float32)
        self.discount = np.zeros(size, np.float32)
        self.size, self.stored, self.head = size, 0, 0

    def add(self, obs, action, ret, nxt, next_mask, discount):
        k = len(action)
        at = (self.head + np.arange(k)) % self.size
        self.obs[at], self.action[at], self.ret[at] = obs, action, ret
        self.next[at], self.next_mask[at], self.discount[at] = nxt, next_mask, discount
        self.head = (self.head + k) % self.size
        self.stored = min(self.stored + k, self.size)


class NStep:
    """Each game's last n moves, turned into n-step transitions as they fall due."""

    def __init__(self, envs_, n, gamma):
        self.n, self.gamma = n, gamma
        self.pending = [[] for _ in range(envs_)]  # per game: (obs, action, reward)

    def push(self, obs, actions, rewards, real_next, next_mask, done):
        out = []
        for i, moves in enumerate(self.pending):
            moves.append((obs[i], actions[i], rewards[i]))
            if done[i]:
                while moves:  # every pending move's return ends with the game
                    out.append(self._transition(moves, real_next[i], next_mask[i], 0.0))
                    moves.pop(0)
            elif len(moves) == self.n:
                out.append(self._transition(moves, real_next[i], next_mask[i],
                                            self.gamma ** self.n))
                moves.pop(0)
        return out

    def _transition(self, moves, nxt, next_mask, discount):
        ret = sum(self.gamma ** k * r for k, (_, _, r) in enumerate(moves))
        return moves[0][0], moves[0][1], ret, nxt, next_mask, discount


def _network(torch, inputs, hidden, layers, outputs):
    parts, width = [], inputs
    for _ in range(layers):
        parts += [torch.nn.Linear(width, hidden), torch.nn.ReLU()]
        width = hidden
    return torch.nn.Sequential(*parts, torch.nn.Linear(width, outputs))


class Learner:
    """The network, its target, the optimizer and one gradient step on a sampled minibatch."""

    def __init__(self, args, torch, inputs, outputs):
        self.torch, self.args = torch, args
        self.net = _network(torch, inputs, args.hidden, args.layers, outputs)
        self.target = copy.deepcopy(self.net)
        self.opt = torch.optim.Adam(self.net.parameters(), lr=args.lr)
        self.updates = 0

    def q(self, obs):
        with self.torch.no_grad():
            x = self.torch.from_numpy(obs.reshape(len(obs), -1).astype(np.float32))
            return self.net(x).numpy()

    def update(self, replay, rng):
        torch, a = self.torch, self.args
        idx = rng.integers(0, replay.stored, a.batch)
        x = torch.from_numpy(replay.obs[idx].astype(np.float32))
        x2 = torch.from_numpy(replay.next[idx].astype(np.float32))
        m2 = torch.from_numpy(replay.next_mask[idx])
        with torch.no_grad():
            best = self.net(x2).masked_fill(~m2, -1e9).argmax(dim=1, keepdim=True)
            bootstrap = self.target(x2).gather(1, best).squeeze(1)
            y = (torch.from_numpy(replay.ret[idx]) +
                 torch.from_numpy(replay.discount[idx]) * bootstrap)
        qa = self.net(x).gather(1, torch.from_numpy(replay.action[idx]).unsqueeze(1)).squeeze(1)
        loss = torch.nn.functional.smooth_l1_loss(qa, y)
        self.opt.zero_grad()
        loss.backward()
        self.opt.step()
        self.updates += 1
        if self.updates % a.target_every == 0:
            self.target.load_state_dict(self.net.state_dict())


def _checkpoints(args):
    if args.marks is not None:
        return args.marks
    return sorted({round(args.games * (k + 1) / args.checkpoints) for k in range(args.checkpoints)})


def run(args, log=lambda text: None):
    import torch  # Debian's python3-torch

    if not hasattr(args, "method"):
        _resolve(args)
    if args.threads:
        torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    vec = envs.make_vec("KRK-v0", num_envs=args.envs, observation=args.view,
                        defender=args.defender, autoreset_mode="same_step")
    obs, info = vec.reset(seed=args.seed)
    mask = vec.action_masks()
    inputs = Inputs(args.features, int(np.prod(obs.shape[1:])))
    actions_count = mask.shape[1]
    learner = Learner(args, torch, inputs.width, actions_count)
    replay = Replay(args.buffer, inputs.width, actions_count)
    nstep = NStep(args.envs, args.n_step, args.gamma)
    games = transitions = 0
    owed = 0.0
    checkpoints = _checkpoints(args)
    next_checkpoint = 0
    curve = []
    learning = evaluating = 0.0
    krk.positions()  # every start, for the exact evaluations (not learning time)
    started = time.process_time()

    while games < args.games:
        epsilon = max(0.05, 1.0 - games / (args.epsilon_until or args.epsilon_games * args.games))
        q = learner.q(inputs(obs))
        q[~mask] = -np.inf
        actions = q.argmax(axis=1)
        for i in np.flatnonzero(rng.random(args.envs) < epsilon):
            actions[i] = rng.choice(np.flatnonzero(mask[i]))
        next_obs, reward, terminated, truncated, info = vec.step(actions)
        done = terminated | truncated
        real_next = next_obs.copy()
        if done.any():
            real_next[done] = info["final_obs"][done]
        next_mask = info["action_mask"].astype(bool)
        emitted = nstep.push(inputs(obs), actions, reward, inputs(real_next), next_mask, done)
        if emitted:
            replay.add(*(np.array(column) for column in zip(*emitted)))
        transitions += args.envs
        # Games that end in the same step as the last one counted are not counted: `games` is
        # exactly --games at the end (the unfinished games' moves are learned from all along).
        games = min(games + int(done.sum()), args.games)
        obs, mask = next_obs, vec.action_masks()

        if replay.stored >= max(args.batch, 1000):
            owed += args.replay_ratio * args.envs
            while owed >= 1:
                learner.update(replay, rng)
                owed -= 1

        while next_checkpoint < len(checkpoints) and games >= checkpoints[next_checkpoint]:
            learning += time.process_time() - started
            t = time.process_time()
            e = evaluate(learner.net, args.view, args.defender, torch, inputs)
            evaluating += time.process_time() - t
            # The checkpoint's game count: a game or two that ended in the same step as the
            # mark-th have been learned from as well.
            point = {"games": checkpoints[next_checkpoint],
                     "exact_mean_white_moves": e["mean_white_moves"],
                     "draw_probability": e["draw_probability"], "mates": e["mates"],
                     "forced_draw_starts": e["forced_draw_starts"], "seconds": learning}
            if "fallback_starts" in e:  # the relational view's: the hand-made choice played
                point["fallback_starts"] = e["fallback_starts"]
            curve.append(point)
            log(f"games {point['games']}: mates from {e['mates']} starts, exact mean "
                f"{point['exact_mean_white_moves']}, draw probability "
                f"{point['draw_probability']:.4f}, learning {learning:.1f} s, evaluation "
                f"{time.process_time() - t:.1f} s")
            next_checkpoint += 1
            started = time.process_time()

    last = curve[-1]
    settings = {k: getattr(args, k) for k in SETTINGS}
    layers = "-".join([str(inputs.width)] + [str(args.hidden)] * args.layers + [str(actions_count)])
    settings.update({"network": f"{layers} MLP, ReLU", "observation": args.view,
                     "torch": torch.__version__, "torch_threads": torch.get_num_threads(),
                     "updates": learner.updates, "transitions": transitions})
    run.net = learner.net  # the last network, for callers that play with it (the tests)
    default_name = (f"dqn-{args.defender}-s{args.seed}" if args.method == "dqn" else
                    f"{args.method.replace('/', '-')}-{args.defender}-s{args.seed}")
    return {"method": args.method, "name": args.name or default_name,
            "defender": args.defender, "seed": args.seed, "games": games,
            "exact_mean_white_moves": last["exact_mean_white_moves"],
            "draw_probability": last["draw_probability"], "seconds": learning,
            "evaluation_seconds": evaluating, "curve": curve, "settings": settings}


def main(argv=None):
    args = _parser().parse_args(argv)
    _resolve(args)
    _check(args)
    db = args.db or os.environ.get("ROOKIE_DB") or "rookie.db"
    result = run(args, log=lambda text: print(text, file=sys.stderr, flush=True))
    if not args.no_store:
        stored = dict(result)
        stored["settings"] = json.dumps(result["settings"], sort_keys=True)
        try:
            _rookie.save_baseline(db, stored)
        except ValueError as e:
            raise SystemExit(f"rookie.dqn: {e}")
        print(f"stored as '{result['name']}' in {db}", file=sys.stderr)
    if args.json:
        print(json.dumps(result))
    else:
        print(f"{result['name']}: {result['games']} games, exact mean white moves "
              f"{result['exact_mean_white_moves']}, draw probability "
              f"{result['draw_probability']:.4f}, {result['seconds']:.1f} s learning")
    return 0


if __name__ == "__main__":
    sys.exit(main())
