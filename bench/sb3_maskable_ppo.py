"""sb3-contrib's MaskablePPO on rookie's KRK-v0, evaluated exactly at game counts (issue 29).

    PYTHONPATH=<gymnasium, stable_baselines3, sb3_contrib>:build/python \\
        /usr/bin/python3 bench/sb3_maskable_ppo.py --view relational --seed 101 \\
        --games 5000,10000,20000

Gymnasium, Stable-Baselines3 and sb3-contrib are not Debian packages, so this is run by hand
with their sources on PYTHONPATH (docs/python.md names the versions checked). MaskablePPO runs
with its library defaults except gamma 0.9 (rookie's KRK discount) and 8 copies of the
environment, so it is the recipe of docs/python.md. It learns from played games only. At each
game count the greedy policy is evaluated exactly over all 175,168 starts against the random
king: on the relational view as an r-space policy (its r-action read once per r-state, at the
r-state's first start), on the board view move by move. One JSON line per checkpoint: games,
steps, the exact figures and the process's CPU seconds so far, the evaluations left out
(start-up, a few seconds, counted in). With --db the run is stored there as a baseline run
(method maskable-ppo/VIEW, name maskable-ppo-VIEW-sSEED) for `rookie report`, beside rookie's
own learners. The same seed gives the same figures (checked: seed 104 twice).
"""

import argparse
import json
import sys
import time

import numpy as np


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--view", choices=("relational", "board"), default="relational")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--games", default="5000,10000,20000",
                   help="comma-separated game counts to evaluate at")
    p.add_argument("--envs", type=int, default=8)
    p.add_argument("--gamma", type=float, default=0.9)
    p.add_argument("--db", help="store the run in this rookie database")
    args = p.parse_args(argv)
    marks = sorted(int(g) for g in args.games.split(","))
    if not marks or marks[0] < 1:
        p.error("--games: positive game counts, comma-separated")

    import torch
    torch.set_num_threads(1)
    import rookie
    from rookie.sb3 import RookieVecEnv
    from sb3_contrib import MaskablePPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import VecMonitor

    starts = rookie.krk.positions()
    keys, first = np.unique(starts["rstate"], return_index=True)

    def evaluate(model):
        if args.view == "relational":
            actions, _ = model.predict(starts["relations"][first],
                                       action_masks=starts["raction_mask"][first],
                                       deterministic=True)
            return rookie.evaluate_rspace(dict(zip(keys.tolist(), actions.tolist())))
        moves = []
        for lo in range(0, len(starts["fen"]), 8192):
            a, _ = model.predict(starts["observation"][lo:lo + 8192],
                                 action_masks=starts["action_mask"][lo:lo + 8192],
                                 deterministic=True)
            moves.append(a)
        return rookie.evaluate_positions(np.concatenate(moves))

    class Checkpoints(BaseCallback):
        def __init__(self):
            super().__init__()
            self.games = 0
            self.next = 0
            self.evaluating = 0.0
            self.curve = []

        def _on_step(self):
            self.games += int(np.sum(self.locals["dones"]))
            while self.next < len(marks) and self.games >= marks[self.next]:
                t = time.process_time()
                e = evaluate(self.model)
                self.evaluating += time.process_time() - t
                point = {"mark": marks[self.next], "games": self.games, "steps": self.num_timesteps,
                         "exact_mean_white_moves": e["mean_white_moves"],
                         "draw_probability": e["draw_probability"], "mates": e["mates"],
                         "forced_draw_starts": e["forced_draw_starts"],
                         "fallback_starts": e.get("fallback_starts"),
                         "seconds": time.process_time() - self.evaluating}
                self.curve.append(point)
                print(json.dumps({"method": method, "seed": args.seed, **point}), flush=True)
                self.next += 1
            return self.next < len(marks)

    method = f"maskable-ppo/{args.view}"
    kwargs = {} if args.view == "relational" else {"observation": "board"}
    env = VecMonitor(RookieVecEnv("KRK-v0", num_envs=args.envs, **kwargs))
    model = MaskablePPO("MlpPolicy", env, gamma=args.gamma, seed=args.seed)
    checkpoints = Checkpoints()
    model.learn(10**9, callback=checkpoints)
    if args.db:
        # Each point at the mark it was taken for (the game that crossed it may be a few later).
        curve = [dict(c, games=c["mark"]) for c in checkpoints.curve]
        settings = {"library": "sb3-contrib MaskablePPO, defaults", "gamma": args.gamma,
                    "envs": args.envs, "policy": "MlpPolicy", "torch_threads": 1,
                    "view": args.view}
        rookie._rookie.save_baseline(args.db, {
            "name": f"maskable-ppo-{args.view}-s{args.seed}", "method": method,
            "defender": "random", "seed": args.seed, "games": marks[-1],
            "seconds": curve[-1]["seconds"], "settings": json.dumps(settings, sort_keys=True),
            "curve": curve})
        print(f"stored as maskable-ppo-{args.view}-s{args.seed} in {args.db}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
