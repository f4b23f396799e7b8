"""The DQN's tuning on development seeds (issue 29; docs/python.md, "The DQN, tuned").

    PYTHONPATH=build/python /usr/bin/python3 bench/dqn_tune.py --grid relational \\
        --seeds 2001-2003 --at 5000,10000,20000 > relational.jsonl

Runs every setting of a named grid (GRIDS below) on each development seed, one process-CPU
thread each, and prints one JSON line per run: the grid's overrides of the DQN's first
settings, the seed, and at each game count the exact mean white moves against the random king,
the draw probability and the learning CPU seconds. --summary reads such lines back and prints,
per setting and game count, the mean over seeds of the exact figure (a run that draws from more
than 0.1% of the starts counts as a draw) and of the CPU seconds: the table the tuned settings
(rookie.dqn.TUNED) were chosen from. Development seeds only; the figures reported are on
evaluation seeds (101 on), run with --tuned.
"""

import argparse
import json
import sys

# The grid crosses the replay ratio, the n-step returns and the network; the target network is
# copied every 500 environment steps' worth of gradient steps (4,000 transitions) whatever the
# ratio; epsilon falls over the first 2,500 games of every run, so that a run's checkpoints are
# the figures of shorter runs. Settings of a 256 x 3 network at ratio 1 would take about
# 3,000 CPU seconds a run of 100,000 games, over the budget (docs/python.md), and are left out.
_BASE = {"epsilon_until": 2500}
_NETS = ({"hidden": 128, "layers": 2}, {"hidden": 256, "layers": 3})


def _crossed(ratios):
    out = []
    for ratio in ratios:
        for n in (1, 3):
            for net in _NETS:
                if ratio == 1.0 and net["layers"] == 3:
                    continue  # over the budget
                target = max(1, round(500 * ratio * 8))
                out.append(dict(_BASE, replay_ratio=ratio, n_step=n, target_every=target, **net))
    return out


GRIDS = {
    "relational": _crossed((0.125, 1.0)),
}


def _seeds(text):
    """LO-HI (or one seed) as a list; None when it is not that."""
    lo, _, hi = text.partition("-")
    try:
        seeds = list(range(int(lo), int(hi or lo) + 1))
    except ValueError:
        return None
    return seeds or None


def _summary(lines):
    rows = {}
    for line in lines:
        run = json.loads(line)
        key = json.dumps(run["overrides"], sort_keys=True)
        for p in run["curve"]:
            p["games"] = max(g for g in run.get("at", [p["games"]]) if g <= p["games"])
            figure = (p["exact_mean_white_moves"] if p["draw_probability"] <= 0.001
                      else float("inf"))
            rows.setdefault((key, p["games"]), []).append((figure, p["seconds"]))
    score = {}
    for (key, games), values in sorted(rows.items(), key=lambda kv: (kv[0][1], kv[0][0])):
        mean = sum(v[0] for v in values) / len(values)
        cpu = sum(v[1] for v in values) / len(values)
        score.setdefault(key, []).append(mean)
        print(f"{games:>7} {mean:8.3f} {cpu:8.1f} s  {len(values)} seeds  {key}")
    # The choice: the lowest mean over the game counts of the mean over seeds (a setting with a
    # drawing run at any count ranks below every setting without).
    print("ranked:")
    for key, means in sorted(score.items(), key=lambda kv: sum(kv[1]) / len(kv[1])):
        print(f"  {sum(means) / len(means):8.3f}  {key}")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--grid", choices=sorted(GRIDS))
    p.add_argument("--seeds", default="2001-2003",
                   help="development seeds, LO-HI (1-99 or 1001 and up)")
    p.add_argument("--at", default="5000,10000,20000", help="game counts to evaluate at")
    p.add_argument("--only", type=int, default=None, help="run the grid's setting of this index")
    p.add_argument("--summary", action="store_true", help="summarize JSON lines from stdin")
    args = p.parse_args(argv)
    if args.summary:
        _summary(sys.stdin)
        return 0
    if args.grid is None:
        p.error("--grid is needed (or --summary)")
    from rookie import dqn
    view = "relational"  # the board view takes the relational view's choice (docs/python.md)
    grid = GRIDS[args.grid]
    if args.only is not None and not 0 <= args.only < len(grid):
        p.error(f"--only {args.only}: the grid has settings 0-{len(grid) - 1}")
    seeds = _seeds(args.seeds)
    if seeds is None:
        p.error(f"--seeds {args.seeds!r}: expected LO-HI")
    if any(100 <= s <= 1000 for s in seeds):
        p.error("--seeds: 100-1000 are evaluation seeds, never tuned on (docs/learner.md)")
    settings = grid if args.only is None else [grid[args.only]]
    for overrides in settings:
        for seed in seeds:
            flags = ["--view", view, "--seed", str(seed), "--at", args.at, "--threads", "1",
                     "--no-store"]
            for k, v in overrides.items():
                flags += ["--" + k.replace("_", "-"), str(v)]
            ns = dqn._parser().parse_args(flags)
            dqn._resolve(ns)
            dqn._check(ns)
            result = dqn.run(ns)
            print(json.dumps({"grid": args.grid, "overrides": overrides, "seed": seed,
                              "at": sorted(int(g) for g in args.at.split(",")),
                              "curve": result["curve"]}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
