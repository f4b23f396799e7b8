"""A deep-RL baseline for KRK: DQN on the board observation (docs/python.md).

    /usr/bin/python3 -m rookie.dqn --games 1000 --seed 3 --json

Learns from played games only, on KRK-v0 with ``observation="board"`` (3 x 8 x 8 piece planes,
128 encoded moves, the legal-move mask): double DQN with a target network, a replay buffer,
Huber loss and Adam, epsilon-greedy over the legal moves. The rewards are the environment's
(+1 mate, -1 a draw: stalemate, the rook taken or the fifty-move rule, 0 otherwise); a step
that ends the game, the fifty-move rule included, is not bootstrapped.

At checkpoints the greedy policy (the legal move of highest Q) is evaluated exactly over all
175,168 starts through rookie.evaluate_positions; that time is not counted as learning time.
The last line (--json) is the run as JSON; the run is stored in the database (--db, else
$ROOKIE_DB, else rookie.db) unless --no-store, for ``rookie report``.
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


def _parser():
    p = argparse.ArgumentParser(prog="python3 -m rookie.dqn", description=__doc__.split("\n")[0])
    p.add_argument("--games", type=int, default=1000, help="games to learn from (default 1000)")
    p.add_argument("--seed", type=int, default=1, help="seed of the network, the games and "
                   "the exploration (default 1)")
    p.add_argument("--defender", choices=("random", "optimal"), default="random",
                   help="black's play, in learning and in the exact evaluation (default random)")
    p.add_argument("--checkpoints", type=int, default=4,
                   help="exact evaluations, evenly spaced, the last after the last game (default 4)")
    p.add_argument("--hidden", type=int, default=128, help="width of the two hidden layers")
    p.add_argument("--envs", type=int, default=8, help="games played at once (default 8)")
    p.add_argument("--batch", type=int, default=64, help="replay minibatch (default 64)")
    p.add_argument("--lr", type=float, default=5e-4, help="Adam's learning rate")
    p.add_argument("--gamma", type=float, default=0.95, help="discount (default 0.95)")
    p.add_argument("--buffer", type=int, default=50_000, help="replay buffer size")
    p.add_argument("--target-every", type=int, default=500,
                   help="gradient steps between target-network copies")
    p.add_argument("--epsilon-games", type=float, default=0.5,
                   help="share of the games over which epsilon falls from 1 to 0.05")
    p.add_argument("--threads", type=int, default=0, help="torch threads (0: torch's default)")
    p.add_argument("--db", default=None, help="database to store the run in")
    p.add_argument("--name", default=None, help="the run's name (default dqn-DEFENDER-sSEED)")
    p.add_argument("--no-store", action="store_true", help="do not store the run")
    p.add_argument("--json", action="store_true", help="end with the run as one JSON line")
    return p


def _check(args):
    for name in ("games", "checkpoints", "hidden", "envs", "batch", "buffer", "target_every"):
        if getattr(args, name) < 1:
            raise SystemExit(f"rookie.dqn: --{name.replace('_', '-')} must be at least 1")
    if args.seed < 0:
        raise SystemExit("rookie.dqn: --seed must be non-negative")
    if not 0 < args.gamma <= 1 or not args.lr > 0 or not 0 < args.epsilon_games <= 1:
        raise SystemExit("rookie.dqn: --gamma and --epsilon-games must be in (0, 1], --lr > 0")
    if args.checkpoints > args.games:
        raise SystemExit("rookie.dqn: --checkpoints cannot exceed --games")


def greedy_actions(net, observations, masks, torch, chunk=8192):
    """The legal move of highest Q for each row (observations uint8 N x 3 x 8 x 8)."""
    out = np.empty(len(observations), dtype=np.int64)
    with torch.no_grad():
        for i in range(0, len(observations), chunk):
            x = torch.from_numpy(observations[i:i + chunk].reshape(-1, 192).astype(np.float32))
            q = net(x).numpy()
            q[~masks[i:i + chunk]] = -np.inf
            out[i:i + chunk] = q.argmax(axis=1)
    return out


def play(net, games, seed, defender, torch=None):
    """How `games` played games end (random starts from `seed`, the fifty-move rule on) under
    the greedy policy of `net`, or uniformly random legal moves when net is None: the shares
    that end in mate, in a draw by the game (stalemate, the rook taken) and by the fifty-move
    rule."""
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


def run(args, log=lambda text: None):
    import torch  # Debian's python3-torch

    if args.threads:
        torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    rng = np.random.default_rng(args.seed)
    net = torch.nn.Sequential(torch.nn.Linear(192, args.hidden), torch.nn.ReLU(),
                              torch.nn.Linear(args.hidden, args.hidden), torch.nn.ReLU(),
                              torch.nn.Linear(args.hidden, krk.BOARD_ACTIONS))
    target = copy.deepcopy(net)
    opt = torch.optim.Adam(net.parameters(), lr=args.lr)

    vec = envs.make_vec("KRK-v0", num_envs=args.envs, observation="board", defender=args.defender,
                        autoreset_mode="same_step")
    obs, info = vec.reset(seed=args.seed)
    mask = vec.action_masks()
    n = args.buffer
    buf_obs = np.zeros((n, 192), np.uint8)
    buf_next = np.zeros((n, 192), np.uint8)
    buf_next_mask = np.zeros((n, krk.BOARD_ACTIONS), bool)
    buf_action = np.zeros(n, np.int64)
    buf_reward = np.zeros(n, np.float32)
    buf_done = np.zeros(n, np.float32)
    stored = head = 0
    games = updates = 0
    checkpoints = sorted({round(args.games * (k + 1) / args.checkpoints)
                          for k in range(args.checkpoints)})
    next_checkpoint = 0
    curve = []
    learning = 0.0
    evaluating = 0.0
    start = krk.positions()  # every start, for the exact evaluations (not learning time)
    started = time.perf_counter()

    while games < args.games:
        epsilon = max(0.05, 1.0 - games / (args.epsilon_games * args.games))
        with torch.no_grad():
            q = net(torch.from_numpy(obs.reshape(args.envs, 192).astype(np.float32))).numpy()
        q[~mask] = -np.inf
        actions = q.argmax(axis=1)
        explore = rng.random(args.envs) < epsilon
        for i in np.flatnonzero(explore):
            actions[i] = rng.choice(np.flatnonzero(mask[i]))
        next_obs, reward, terminated, truncated, info = vec.step(actions)
        done = terminated | truncated
        real_next = next_obs.copy()
        if done.any():
            real_next[done] = info["final_obs"][done]
        for i in range(args.envs):
            buf_obs[head] = obs[i].reshape(192)
            buf_next[head] = real_next[i].reshape(192)
            buf_next_mask[head] = info["action_mask"][i] if not done[i] else True
            buf_action[head] = actions[i]
            buf_reward[head] = reward[i]
            buf_done[head] = float(done[i])
            head = (head + 1) % n
            stored = min(stored + 1, n)
        # Games that end in the same step as the last one counted are not counted: `games` is
        # exactly --games at the end (the unfinished games' moves are learned from all along).
        games = min(games + int(done.sum()), args.games)
        obs, mask = next_obs, vec.action_masks()

        if stored >= max(args.batch, 1000):
            idx = rng.integers(0, stored, args.batch)
            x = torch.from_numpy(buf_obs[idx].astype(np.float32))
            x2 = torch.from_numpy(buf_next[idx].astype(np.float32))
            m2 = torch.from_numpy(buf_next_mask[idx])
            with torch.no_grad():
                online = net(x2).masked_fill(~m2, -1e9)
                best = online.argmax(dim=1, keepdim=True)
                bootstrap = target(x2).gather(1, best).squeeze(1)
                y = (torch.from_numpy(buf_reward[idx]) +
                     args.gamma * (1 - torch.from_numpy(buf_done[idx])) * bootstrap)
            qa = net(x).gather(1, torch.from_numpy(buf_action[idx]).unsqueeze(1)).squeeze(1)
            loss = torch.nn.functional.smooth_l1_loss(qa, y)
            opt.zero_grad()
            loss.backward()
            opt.step()
            updates += 1
            if updates % args.target_every == 0:
                target.load_state_dict(net.state_dict())

        while next_checkpoint < len(checkpoints) and games >= checkpoints[next_checkpoint]:
            learning += time.perf_counter() - started
            t = time.perf_counter()
            greedy = greedy_actions(net, start["observation"], start["action_mask"], torch)
            e = krk.evaluate_positions(greedy, args.defender)
            evaluating += time.perf_counter() - t
            point = {"games": games, "exact_mean_white_moves": e["mean_white_moves"],
                     "draw_probability": e["draw_probability"], "mates": e["mates"],
                     "forced_draw_starts": e["forced_draw_starts"], "seconds": learning}
            curve.append(point)
            log(f"games {games}: mates from {e['mates']} starts, exact mean "
                f"{point['exact_mean_white_moves']}, draw probability "
                f"{point['draw_probability']:.4f}, learning {learning:.1f} s, evaluation "
                f"{time.perf_counter() - t:.1f} s")
            next_checkpoint += 1
            started = time.perf_counter()

    last = curve[-1]
    settings = {k: getattr(args, k) for k in ("hidden", "envs", "batch", "lr", "gamma", "buffer",
                                              "target_every", "epsilon_games")}
    settings.update({"network": f"192-{args.hidden}-{args.hidden}-128 MLP, ReLU",
                     "observation": "board", "torch": torch.__version__,
                     "torch_threads": torch.get_num_threads(), "updates": updates})
    run.net = net  # the last network, for callers that play with it (the tests)
    return {"method": "dqn", "name": args.name or f"dqn-{args.defender}-s{args.seed}",
            "defender": args.defender, "seed": args.seed, "games": games,
            "exact_mean_white_moves": last["exact_mean_white_moves"],
            "draw_probability": last["draw_probability"], "seconds": learning,
            "evaluation_seconds": evaluating, "curve": curve, "settings": settings}


def main(argv=None):
    args = _parser().parse_args(argv)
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
