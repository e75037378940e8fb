"""Strong-scaling report from perf/scaling's runs: a CSV, a markdown table and a plot.

Usage: scaling_report.py OUT CONFIG... (CONFIG as RxT; OUT/CONFIG/RUN holds log, timer.<rank>)
Of each configuration's runs the one with the median step-loop time is reported.
Each phase is the kernel timer's time outside nested regions ("self"), the largest over ranks:
the slowest rank's, which is what the others wait for (waiting itself shows up in the halo
exchange, where ranks meet). Efficiency is T(1x1) / (R T x T(RxT)) on the step loop's time.
"""
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FIXED = [
    ("neighbour build", ("billow::HydroDriver::rebuildNeighbors",
                         "billow::HydroDriver::refreshNeighbors", "billow::Halo::plan")),
    ("migration", ("billow::Domains::distribute",)),
    ("halo exchange", ("billow::Halo::exchange",)),
    ("I/O", ("billow::Simulation::snapshot",)),
]
PASS_PREFIXES = ("billow::Sph::", "billow::Mfm::", "billow::SmoothingLength", "billow::WakeUp")
CORES = os.cpu_count() or 1


def regions(path):
    """Region name -> self seconds from one timer file."""
    out, inside = {}, False
    for line in open(path):
        if line.startswith("region"):
            inside = True
            continue
        if inside and not line.strip():
            break
        if inside:
            name, _, self_s = line.split()[:3]
            out[name] = float(self_s)
    return out


def timing(log):
    line = next(l for l in open(log) if l.startswith("billow: timing:"))
    m = re.search(r"timing: ([0-9.e+-]+) s in ([0-9]+) steps, ([0-9.e+-]+) particle updates", line)
    return float(m.group(1)), int(m.group(2)), float(m.group(3))


def main():
    out, configs = sys.argv[1], sys.argv[2:]
    rows, pass_names = [], set()
    for config in configs:
        ranks, threads = (int(v) for v in config.split("x"))
        runs = sorted((timing(os.path.join(out, config, r, "log")), r)
                      for r in os.listdir(os.path.join(out, config)))
        (seconds, steps, updates), run = runs[(len(runs) - 1) // 2]
        d = os.path.join(out, config, run)
        per_rank = [regions(os.path.join(d, f)) for f in sorted(os.listdir(d))
                    if f.startswith("timer.")]
        phase = {}
        for label, names in FIXED:
            phase[label] = max(sum(r.get(n, 0.0) for n in names) for r in per_rank)
        for r in per_rank:
            pass_names.update(n for n in r if n.startswith(PASS_PREFIXES))
        rows.append(dict(config=config, ranks=ranks, threads=threads, steps=steps,
                         step_seconds=seconds, updates=updates, per_rank=per_rank, phase=phase,
                         all_seconds=[r[0][0] for r in runs]))
    passes = sorted(pass_names)
    base = next((r for r in rows if r["config"] == "1x1"), rows[0])
    header = ["config", "ranks", "threads", "oversubscribed", "steps", "seconds_per_step",
              "efficiency", "step_loop_seconds_of_runs"] + [label for label, _ in FIXED] + passes
    table = []
    for r in rows:
        cores = r["ranks"] * r["threads"]
        eff = base["step_seconds"] * base["ranks"] * base["threads"] / (cores * r["step_seconds"])
        values = [r["phase"][label] / r["steps"] for label, _ in FIXED]
        values += [max(pr.get(p, 0.0) for pr in r["per_rank"]) / r["steps"] for p in passes]
        spread = " ".join(f"{v:.3g}" for v in sorted(r["all_seconds"]))
        table.append([r["config"], r["ranks"], r["threads"], "yes" if cores > CORES else "no",
                      r["steps"], r["step_seconds"] / r["steps"], eff, spread] + values)
    tmp = os.path.join(out, "scaling.csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(table)
    os.replace(tmp, os.path.join(out, "scaling.csv"))

    short = [h.replace("billow::", "") for h in header]
    md = ["| " + " | ".join(short) + " |", "|" + "---|" * len(short)]
    for t in table:
        md.append("| " + " | ".join(f"{v:.4g}" if isinstance(v, float) else str(v) for v in t)
                  + " |")
    text = ("Seconds per step (phases: the slowest rank's time outside nested regions, per "
            "step of the run including its set-up; the step column is the step loop alone).\n\n"
            + "\n".join(md) + "\n")
    tmp = os.path.join(out, "scaling.md.tmp")
    open(tmp, "w").write(text)
    os.replace(tmp, os.path.join(out, "scaling.md"))
    print(text)

    fig, ax = plt.subplots(figsize=(7, 4))
    labels = [t[0] for t in table]
    bottom = [0.0] * len(table)
    for k, name in enumerate(header[8:]):
        values = [t[8 + k] for t in table]
        ax.bar(labels, values, bottom=bottom, label=name.replace("billow::", ""))
        bottom = [b + v for b, v in zip(bottom, values)]
    ax.plot(labels, [t[5] for t in table], "k_", markersize=30, label="step loop")
    ax.set_xlabel("ranks x threads")
    ax.set_ylabel("seconds per step")
    ax.legend(fontsize=6, ncol=2)
    fig.tight_layout()
    tmp = os.path.join(out, "scaling.png.tmp.png")
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, os.path.join(out, "scaling.png"))


if __name__ == "__main__":
    main()
