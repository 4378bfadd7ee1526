"""Expert success per task type and split (the table in docs/DATASET.md).

For every split and task type it samples ``--n`` feasible tasks as the generator does
(``sampler.sample_task`` with that task type, scenes drawn uniformly from the split's
floorplans that pose the type; valid_seen draws from the training floorplans), runs the batched
expert on them in batches of ``--batch`` (64x64 camera, as ``GenConfig``), and prints success
per (split, type), per type and per split, with every failure and its reason. Each attempt is
written to ``--out`` (JSON lines: task, reset seed, success, reason), so failures can be rerun
with ``--tasks``.

  PYTHONPATH=. python bench/bench_expert.py --n 28 --seed 2 --out /tmp/expert.jsonl
  PYTHONPATH=. python bench/bench_expert.py --tasks /tmp/failures.jsonl   # rerun some
"""

from __future__ import annotations

import argparse
import collections
import hashlib
import json
import time

import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.data import generate as G
from lacma_mjx.scenes import catalog
from lacma_mjx.sim.actions import Failure
from lacma_mjx.tasks import goals, sampler
from lacma_mjx.tasks import plan as planning
from lacma_mjx.tasks.expert import ERROR_NAMES, Program
from lacma_mjx.tasks.spec import InfeasibleTask, TaskSpec
from lacma_mjx.utils import enable_compile_cache


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--splits", default=",".join(G.SPLITS))
    p.add_argument("--types", default=",".join(catalog.TASK_TYPES))
    p.add_argument("--n", type=int, default=16, help="attempts per task type and split")
    p.add_argument("--batch", type=int, default=16)
    p.add_argument("--scenes", type=int, default=0, help="scenes per split (0: all)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default="expert_success.jsonl")
    p.add_argument("--tasks", help="JSON lines with task and reset_seed to rerun instead")
    p.add_argument("--cache", default=".cache/jax", help="JAX compilation cache ('' : none)")
    a = p.parse_args()
    enable_compile_cache(a.cache)

    t0 = time.time()
    gen = G.Generator(G.GenConfig(scenes_per_split=a.scenes, batch=a.batch))
    jobs = []  # (split, task, reset seed)
    if a.tasks:
        with open(a.tasks) as f:
            for line in f:
                d = json.loads(line)
                jobs.append((d["split"], TaskSpec.from_json(d["task"]), d["reset_seed"]))
    else:
        for split in a.splits.split(","):
            h = hashlib.sha256(f"{a.seed}/{split}".encode()).digest()
            rng = np.random.default_rng(int.from_bytes(h[:4], "little"))
            for tt in a.types.split(","):
                pool = [n for n in gen.split_scenes[split]
                        if gen.specs[n].room_type in catalog.TASK_ROOMS[tt]]
                k = 0
                while k < a.n:
                    name = pool[int(rng.integers(len(pool)))]
                    if name not in gen._feasible:
                        gen._feasible[name] = sampler.feasible_by_type(gen.specs[name])
                    try:
                        task = sampler.sample_task(gen.specs[name], rng, task_type=tt,
                                                   feasible=gen._feasible[name])
                    except InfeasibleTask:
                        continue
                    jobs.append((split, task, int(rng.integers(2**31 - 1))))
                    k += 1
    print(f"{len(gen.names)} scenes, {len(jobs)} attempts", flush=True)
    res = []
    with open(a.out, "w") as fout:
        for s in range(0, len(jobs), a.batch):
            chunk = jobs[s:s + a.batch]
            pad = chunk + [chunk[-1]] * (a.batch - len(chunk))  # one compiled batch size
            tasks = [t for _, t, _ in pad]
            prog = Program.stack([planning.ops_array(planning.plan_task(gen.specs[t.scene], t)[1])
                                  for t in tasks])
            keys = jnp.stack([jax.random.PRNGKey(sd) for _, _, sd in pad])
            state = gen._reset(jnp.asarray([gen.names.index(t.scene) for t in tasks], jnp.int32),
                               keys)
            t1 = time.time()
            out = gen.expert.rollout(state, prog)
            sat, tot = (np.asarray(x) for x in gen._goals(goals.TaskArrays.stack(tasks),
                                                          out["env_state"].pipeline_state))
            es = out["expert"]
            for b, (split, task, sd) in enumerate(chunk):
                ok = bool(sat[b] == tot[b])
                fo = int(es.fail_op[b])
                reason = "" if ok else (
                    ERROR_NAMES[int(es.error[b])] if es.error[b] else
                    f"{Failure(int(es.fail_code[b])).name} at op {fo}" if fo >= 0 else
                    "goal not met")
                r = {"split": split, "scene": task.scene, "task": task.to_json(),
                     "reset_seed": sd, "ok": ok, "reason": reason,
                     "length": int(out["length"][b]), "goal_conditions": [int(sat[b]),
                                                                          int(tot[b])]}
                res.append(r)
                fout.write(json.dumps(r) + "\n")
                if not ok:
                    print("FAIL", split, task.scene, task.task_type, task.object, task.parent,
                          task.mrecep or "", "sliced" if task.sliced else "", "|", reason,
                          flush=True)
            print(f"batch {s // a.batch}: {time.time() - t1:.1f}s, {out['actions'].shape[1]} "
                  f"steps", flush=True)
    tab = collections.defaultdict(lambda: [0, 0])
    for r in res:
        for key in (r["split"], r["task"]["task_type"], (r["split"], r["task"]["task_type"]),
                    "all"):
            tab[key][0] += r["ok"]
            tab[key][1] += 1
    for k in sorted(tab, key=str):
        print(k, f"{tab[k][0]} / {tab[k][1]}", f"{100 * tab[k][0] / tab[k][1]:.1f}%")
    print("reasons", collections.Counter(r["reason"] for r in res if not r["ok"]).most_common())
    print(f"total {time.time() - t0:.0f}s")


if __name__ == "__main__":
    main()
