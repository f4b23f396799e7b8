"""Environment throughput: steps a second of make_vec(id, num_envs=N), stepped from Python.

    /usr/bin/python3 -m rookie.bench [--seconds S] [--repeats R] [--krk-sizes 8,12] [--json]

Each measurement steps every copy with its first offered action (a numpy argmax over the
action mask, counted in the time) for about S seconds and reports the median over R repeats,
per environment and batch size. Run it pinned to one core (taskset -c 0) to read the figure
per core; the goal for KRK-v0 relational is 1,000,000 steps a second.
"""

import argparse
import json
import statistics
import sys
import time

from . import envs

CASES = [("KRK-v0", {"observation": "relational"}), ("KRK-v0", {"observation": "board"}),
         ("Grid-v0", {}), ("Taxi-v0", {})]


def measure(env_id, kwargs, num_envs, seconds):
    vec = envs.make_vec(env_id, num_envs=num_envs, autoreset_mode="same_step", **kwargs)
    obs, info = vec.reset(seed=1)
    steps, start = 0, time.perf_counter()
    while True:
        for _ in range(20):
            obs, reward, terminated, truncated, info = vec.step(info["action_mask"].argmax(axis=1))
        steps += 20 * num_envs
        elapsed = time.perf_counter() - start
        if elapsed >= seconds:
            return steps / elapsed


def main(argv=None):
    p = argparse.ArgumentParser(prog="python3 -m rookie.bench", description=__doc__.split("\n")[0])
    p.add_argument("--seconds", type=float, default=1.0, help="time per measurement")
    p.add_argument("--repeats", type=int, default=5, help="measurements per case (median)")
    p.add_argument("--sizes", default="1,64,1024", help="batch sizes, comma-separated")
    p.add_argument("--krk-sizes", default="8", help="KRK-v0's boards (n x n), comma-separated")
    p.add_argument("--json", action="store_true", help="one JSON document")
    args = p.parse_args(argv)
    if args.seconds <= 0 or args.repeats < 1:
        raise SystemExit("rookie.bench: --seconds must be positive and --repeats at least 1")
    try:
        sizes = [int(s) for s in args.sizes.split(",")]
        boards = [int(s) for s in args.krk_sizes.split(",")]
    except ValueError:
        raise SystemExit(f"rookie.bench: --sizes '{args.sizes}' and --krk-sizes "
                         f"'{args.krk_sizes}' must be lists of integers")
    cases = [(env_id, {**kwargs, "size": b} if b not in (None, 8) else kwargs)
             for env_id, kwargs in CASES for b in (boards if env_id == "KRK-v0" else [None])]
    rows = []
    for b in boards:  # the shared KRK tables and each board's tablebase, outside the timings
        try:
            envs.make_vec("KRK-v0", size=b)
        except ValueError as e:
            raise SystemExit(f"rookie.bench: --krk-sizes: {e}")
    for env_id, kwargs in cases:
        for n in sizes:
            runs = [measure(env_id, kwargs, n, args.seconds) for _ in range(args.repeats)]
            rows.append({"env": env_id, **kwargs, "num_envs": n,
                         "steps_per_second": statistics.median(runs),
                         "min": min(runs), "max": max(runs)})
            if not args.json:
                label = env_id + "".join(f" {k}={v}" for k, v in kwargs.items())
                print(f"{label:40} num_envs={n:5}  {statistics.median(runs):12,.0f} steps/s "
                      f"(median of {args.repeats}; {min(runs):,.0f}..{max(runs):,.0f})",
                      flush=True)
    if args.json:
        print(json.dumps(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
