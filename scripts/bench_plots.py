#!/usr/bin/python3
"""bench_plots.py: the charts of `make bench`, from the files scripts/bench.sh writes.
    scripts/bench_plots.py BENCH_DIR        (Debian's python3-matplotlib: run with /usr/bin/python3)
Reads rtl.csv, latency.csv, and volpack.txt (the table of tvr beside VolPack that
scripts/bench.sh writes) or, without it, software.txt; writes cycles.png,
latency.png, leaping.png and fps.png into BENCH_DIR. A missing input skips its chart."""
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MODES = ["firsthit-phong", "composite", "mip"]


def read_csv(path):
    if not os.path.isfile(path):
        return []
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k, v in r.items():
            if k not in ("volume", "mode", "leap") and v not in (None, ""):
                r[k] = float(v)
    return rows


def cycles_by_stage(rows, out):
    """Stacked bars: where the cycles of a frame go, per volume, mode and P (leaping on)."""
    rows = [r for r in rows if r["leap"] == "on"]
    if not rows:
        return False
    parts = [("voxel reads (samples / P)", "#4c72b0"), ("leap beats", "#55a868"),
             ("waiting for voxels (stall_rsp)", "#c44e52"), ("request stalls (stall_req)", "#dd8452"),
             ("output stalls (stall_out)", "#8172b3"), ("rest: set-up, shading, warp, drain", "#937860"),
             ("brick scan (before START, once per volume)", "#cccccc")]
    labels, stacks = [], []
    for r in sorted(rows, key=lambda r: (r["volume"], MODES.index(r["mode"]) if r["mode"] in MODES else 9, -r["P"])):
        p = r["P"]
        reads, leaps = r["samples"] / p, r["leaps"]
        rsp, req, outs = r["stall_rsp"], r["stall_req"], r["stall_out"]
        rest = max(0.0, r["cycles"] - reads - leaps - rsp - req - outs)
        labels.append("%s\n%s\nP=%d" % (r["volume"], r["mode"], p))
        stacks.append([reads, leaps, rsp, req, outs, rest, r["scan_cycles"]])
    fig, ax = plt.subplots(figsize=(max(8, 0.9 * len(labels)), 5.5))
    bottom = [0.0] * len(labels)
    for i, (name, colour) in enumerate(parts):
        vals = [s[i] / 1e6 for s in stacks]
        ax.bar(range(len(labels)), vals, bottom=bottom, color=colour, label=name)
        bottom = [b + v for b, v in zip(bottom, vals)]
    ax.set_xticks(range(len(labels)))
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_ylabel("million cycles per frame")
    ax.set_title("RTL cycles per 256x256 frame by stage and P (tvr-sim, memory latency 0, leaping on)")
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return True


def latency(rows, out):
    if not rows:
        return False
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for mode in sorted({r["mode"] for r in rows}):
        pts = sorted((r["mem_latency"], r["samples"] / r["cycles"]) for r in rows if r["mode"] == mode)
        ax.plot([x for x, _ in pts], [y for _, y in pts], marker="o", label=mode)
    p = max(r["P"] for r in rows)
    ax.axhline(p, color="gray", linestyle="--", linewidth=1)
    ax.text(0, p * 0.97, "P = %d samples per cycle" % p, va="top", fontsize=8, color="gray")
    ax.set_xlabel("memory latency (cycles after the request)")
    ax.set_ylabel("samples per cycle")
    ax.set_ylim(0, p * 1.05)
    ax.set_title("Samples per cycle against memory latency (engine CT, P = %d)" % p)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return True


def leaping(rows, out):
    pairs = {}
    for r in rows:
        if r["P"] == 4:
            pairs.setdefault((r["volume"], r["mode"]), {})[r["leap"]] = r
    keys = [k for k in sorted(pairs, key=lambda k: (k[0], MODES.index(k[1]) if k[1] in MODES else 9))
            if {"on", "off"} <= pairs[k].keys()]
    if not keys:
        return False
    fig, ax = plt.subplots(figsize=(max(7, 1.3 * len(keys)), 4.5))
    x = range(len(keys))
    off = [pairs[k]["off"]["cycles"] / 1e6 for k in keys]
    on = [pairs[k]["on"]["cycles"] / 1e6 for k in keys]
    ax.bar([i - 0.2 for i in x], off, width=0.4, label="leaping off", color="#999999")
    ax.bar([i + 0.2 for i in x], on, width=0.4, label="leaping on", color="#4c72b0")
    for i, k in enumerate(keys):
        saved_c = 1 - pairs[k]["on"]["cycles"] / pairs[k]["off"]["cycles"]
        saved_s = 1 - pairs[k]["on"]["samples"] / pairs[k]["off"]["samples"]
        ax.text(i, max(off[i], on[i]) * 1.02, "-%.0f %% cycles\n-%.0f %% samples" % (100 * saved_c, 100 * saved_s),
                ha="center", fontsize=7)
    ax.set_xticks(list(x))
    ax.set_xticklabels(["%s\n%s" % k for k in keys], fontsize=8)
    ax.set_ylabel("million cycles per frame")
    ax.set_ylim(0, max(off + on) * 1.25)
    ax.set_title("What space leaping saves, per mode (RTL, P = 4, same image)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return True


def first_number(cell):
    m = re.search(r"[\d.]+", cell)
    return float(m.group(0)) if m else None


def fps_bars(bench_dir):
    """(label, ms) bars: the table of volpack.txt (tvr and VolPack in the same run) when it has
    one, else software.txt (tvr only)."""
    bars = []
    vp_path = os.path.join(bench_dir, "volpack.txt")
    if os.path.isfile(vp_path):
        heads = None
        for line in open(vp_path):
            if not line.startswith("|") or line.startswith("|---"):
                continue
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if heads is None:
                heads = cells
                continue
            frame = re.sub(r"\s*`[^`]*`", "", cells[0])
            for head, cell in zip(heads[1:], cells[1:]):
                ms = first_number(cell)
                if ms and "first frame" not in head:
                    bars.append(("%s: %s" % (frame, head), ms))
    if bars:
        return bars, True
    sw = os.path.join(bench_dir, "software.txt")
    if os.path.isfile(sw):
        lines = open(sw).read().splitlines()
        if lines:
            heads = re.split(r"\s{2,}", lines[0].strip())[1:]
            for line in lines[1:]:
                w = line.split()
                for head, v in zip(heads, w[1:]):
                    if re.fullmatch(r"[\d.]+", v):
                        bars.append(("tvr %s: %s" % (w[0], head), float(v)))
    return bars, False


def fps(bench_dir, out):
    bars, with_volpack = fps_bars(bench_dir)
    if not bars:
        return False
    fig, ax = plt.subplots(figsize=(8.5, 0.3 * len(bars) + 1.6))
    colours = ["#c44e52" if "VolPack" in lab else "#999999" if "model" in lab else "#4c72b0" for lab, _ in bars]
    ax.barh(range(len(bars)), [1000.0 / ms for _, ms in bars], color=colours)
    ax.set_yticks(range(len(bars)))
    ax.set_yticklabels([lab for lab, _ in bars], fontsize=7)
    ax.invert_yaxis()
    for i, (_, ms) in enumerate(bars):
        ax.text(1000.0 / ms, i, " %.1f" % (1000.0 / ms), va="center", fontsize=7)
    ax.set_xlabel("frames per second (best frame; software, this machine)")
    title = "Engine CT, 512x512: tvr (blue; stage model grey) against VolPack (red)" if with_volpack else \
        "Engine CT, 512x512, tvr (no VolPack figures: volpack.txt has no table)"
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return True


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    d = sys.argv[1]
    rtl = read_csv(os.path.join(d, "rtl.csv"))
    made = []
    for name, ok in (("cycles.png", cycles_by_stage(rtl, os.path.join(d, "cycles.png"))),
                     ("latency.png", latency(read_csv(os.path.join(d, "latency.csv")), os.path.join(d, "latency.png"))),
                     ("leaping.png", leaping(rtl, os.path.join(d, "leaping.png"))),
                     ("fps.png", fps(d, os.path.join(d, "fps.png")))):
        print("bench_plots: %s %s" % (os.path.join(d, name), "written" if ok else "skipped (no input)"))
        made.append(ok)
    return 0 if all(made) else 1


if __name__ == "__main__":
    sys.exit(main())
