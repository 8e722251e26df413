#!/usr/bin/python3
"""Turns a paprsek-bench JSON report into docs/BENCHMARKS.md with PNG plots.

    paprsek-bench --full --json bench.json
    bench/stream_bench.py --json stream.json     # optional: the streaming section
    bench/make_benchmarks_md.py bench.json --stream stream.json

Runs on Debian's python3 with python3-matplotlib (.ci/setup.sh --bench).

Writes docs/BENCHMARKS.md and docs/bench/*.png (paths relative to the
repository root unless --out/--plots say otherwise). The page is generated:
edit this script, not the page.
"""

import argparse
import json
import os
import sys
from collections import OrderedDict

try:
    import matplotlib
except ImportError:
    sys.exit("make_benchmarks_md.py: needs matplotlib: install python3-matplotlib "
             "(.ci/setup.sh --bench) and run with /usr/bin/python3")

matplotlib.use("Agg")  # no display: files only
import matplotlib.pyplot as plt  # noqa: E402

from stream_section import stream_section  # noqa: E402
from subsample_section import subsample_section  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MESH_MODES = ["reference", "ours x1", "ours x8", "ours x16", "embree x1", "embree x16"]


# --- small helpers -----------------------------------------------------------

def is_figure(cell):
    text = str(cell).rstrip("x%")
    try:
        float(text)
        return True
    except ValueError:
        return text == "-"


def table(header, rows):
    """A Markdown table; columns of figures right-aligned."""
    align = ["---:" if rows and all(is_figure(r[i]) for r in rows) else "---"
             for i in range(len(header))]
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(align) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def num(value, digits=2):
    return "-" if value is None else f"{value:.{digits}f}"


def ratio(a, b):
    return f"{a / b:.2f}x" if a and b else "-"


def records(report, section, kind=None):
    recs = report.get("sections", {}).get(section, {}).get("records", [])
    return [r for r in recs if kind is None or r.get("type", "frame") == kind]


def notes(report, section):
    items = report.get("sections", {}).get(section, {}).get("notes", [])
    return "".join(f"- {n}\n" for n in items) + ("\n" if items else "")


def cpu_from_proc():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


class Plots:
    """Saves figures under `directory`, returns Markdown image links relative to the page."""

    def __init__(self, directory, page_dir):
        self.directory = directory
        self.page_dir = page_dir
        os.makedirs(directory, exist_ok=True)

    def save(self, fig, name, alt):
        path = os.path.join(self.directory, name)
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)
        return f"![{alt}]({os.path.relpath(path, self.page_dir)})\n\n"


def bars(ax, groups, series, values, ylabel):
    """Grouped bars: values[s][g] for series s in group g (None: no bar)."""
    width = 0.8 / max(1, len(series))
    for i, s in enumerate(series):
        xs = [g + (i - (len(series) - 1) / 2) * width for g in range(len(groups))]
        ys = [values[s][g] or 0 for g in range(len(groups))]
        ax.bar(xs, ys, width, label=s)
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels(groups)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize="small")
    ax.grid(axis="y", alpha=0.3)


def frame_rows(recs, variant_label=True):
    rows = []
    for r in recs:
        rays = r["rays"]
        ms = r["median_ms"]
        per = lambda n: num(n / ms / 1000 if ms else None)  # noqa: E731
        row = [r["case"], f'{r["width"]}x{r["height"]}', r["threads"]]
        if variant_label:
            row.append(r["variant"])
        row += [r["frames"], num(r["first_ms"], 1), num(ms, 1), num(r["fps"]),
                per(rays["primary"]), per(rays["shadow"]),
                per(rays["reflection"] + rays["refraction"]), num(r["mrays_total"])]
        rows.append(row)
    return rows


FRAME_HEADER = ["case", "size", "threads", "variant", "frames", "first frame ms", "median ms",
                "fps", "primary Mr/s", "shadow Mr/s", "secondary Mr/s", "total Mr/s"]


# --- sections ------------------------------------------------------------------

def shown_command(command):
    """The command as run, with file arguments named without their folders."""
    words = command.split()
    return " ".join(os.path.basename(w) if i > 0 and words[i - 1] in ("--json", "--mesh") else w
                    for i, w in enumerate(words))


def machine_section(report):
    m = report.get("machine", {})
    o = report.get("options", {})
    embree = m.get("embree")
    cpu = m.get("cpu") or cpu_from_proc()
    lines = [
        f"- CPU: {cpu}, {m.get('physical_cores', '?')} cores, {m.get('logical_cpus', '?')} logical CPUs;"
        f" widest SIMD packet of this build: {m.get('native_lanes', '?')} lanes",
        f"- Compiler: {m.get('compiler', '?')}, {m.get('build_type', '?')} build",
        f"- Flags: `{' '.join(m.get('build_flags', '').split())}`",
        f"- Embree: {embree['version']} (Debian), native 16-wide packets: "
        f"{'yes' if embree.get('native_ray16') else 'no'}" if embree else "- Embree: not built in",
        f"- Date: {m.get('date', '?')}",
        f"- Command: `{shown_command(o.get('command', 'paprsek-bench'))}` ({'full' if o.get('full') else 'short'} run: "
        f"median of {o.get('reps')} repetitions per ray measurement, of up to {o.get('frames')} frames "
        f"per renderer measurement, after a warm-up)",
    ]
    return "## Machine\n\n" + "\n".join(lines) + "\n\n"


def mesh_section(report, plots):
    out = ["## Mesh rays: ours against Embree\n\n",
           "The same rays through each mode: primary rays in 4x4 pixel blocks (4x2 for 8 lanes), "
           "then shadow rays from the baseline's primary hits to the light. Mrays/s is the median "
           "over repetitions; *agree* is the lowest share of rays on which a mode matches the "
           "baseline (Embree's single-ray API) on hit or miss (the run fails below 99.9%).\n\n"]
    builds = records(report, "mesh", "build")
    if builds:
        out.append("### Build\n\n")
        out.append(table(["mesh", "triangles", "ours ms", "ours ms/Mtri", "Embree commit ms",
                          "Embree ms/Mtri", "reference mesh BVH ms"],
                         [[b["mesh"], b["triangles"], num(b["ours_ms"], 1), num(b["ours_ms_per_mtri"], 1),
                           num(b["embree_ms"], 1) if b["embree_ms"] else "-",
                           num(b["embree_ms_per_mtri"], 1) if b["embree_ms"] else "-",
                           num(b["reference_ms"], 1)] for b in builds]))
        out.append("\nEmbree's commit uses its own thread pool (all CPUs).\n\n")
    rays = records(report, "mesh", "rays")
    grouped = OrderedDict()
    for r in rays:
        grouped.setdefault((r["mesh"], r["triangles"], r["rays"], r["threads"]), {})[r["mode"]] = r
    rows = []
    for (mesh, tris, kind, threads), modes in grouped.items():
        m = {k: v["mrays"] for k, v in modes.items()}
        ours_pkt = max([m.get("ours x8", 0), m.get("ours x16", 0)])
        ours_best = max([m.get("ours x1", 0), ours_pkt])
        rows.append([mesh, tris, kind, threads] + [num(m.get(k)) for k in MESH_MODES] +
                    [ratio(ours_pkt, m.get("embree x16")), ratio(ours_best, m.get("embree x1")),
                     f'{100 * min(v["agreement"] for v in modes.values()):.3f}%'])
    if rows:
        out.append("### Mrays/s\n\n")
        out.append(table(["mesh", "triangles", "rays", "threads"] + MESH_MODES +
                         ["ours packets / Embree x16", "ours best / Embree x1", "agree"], rows))
        out.append("\n")
        out.append(mesh_plot(grouped, plots))
    targets = records(report, "mesh", "target")
    if targets:
        out.append("### Targets\n\n")
        out.append(table(["mesh", "threads", "target", "ratio", "goal", ""],
                         [[t["mesh"], t["threads"], t["what"], f'{t["ratio"]:.2f}x', f'{t["goal"]:.1f}x',
                           "met" if t["ratio"] >= t["goal"] else "not met"] for t in targets]))
        out.append("\n")
    out.append(notes(report, "mesh"))
    return "".join(out)


def mesh_plot(grouped, plots):
    top = max(k[3] for k in grouped)
    keys = [k for k in grouped if k[3] == top]
    if not keys:
        return ""
    groups = [f"{k[0]}\n{k[2]}" for k in keys]
    modes = [m for m in MESH_MODES if any(m in grouped[k] for k in keys)]
    values = {m: [grouped[k][m]["mrays"] if m in grouped[k] else None for k in keys] for m in modes}
    fig, ax = plt.subplots(figsize=(9, 4.5))
    bars(ax, groups, modes, values, "Mrays/s")
    ax.set_title(f"Mesh rays, {top} threads")
    return plots.save(fig, "mesh_mrays.png", "Mesh Mrays/s by mode")


def frames_section(report, plots, section, title, intro, plot_fn=None):
    recs = records(report, section, "frame")
    if not recs:
        return ""
    out = [f"## {title}\n\n", intro, "\n\n", table(FRAME_HEADER, frame_rows(recs)), "\n"]
    if plot_fn:
        out.append(plot_fn(recs, plots))
    out.append(notes(report, section))
    return "".join(out)


def variant_bars(recs, plots, name, title):
    top = max(r["threads"] for r in recs)
    recs = [r for r in recs if r["threads"] == top]
    cases = list(OrderedDict.fromkeys(f'{r["case"]} {r["width"]}x{r["height"]}' for r in recs))
    variants = list(OrderedDict.fromkeys(r["variant"] for r in recs))
    values = {v: [None] * len(cases) for v in variants}
    for r in recs:
        values[r["variant"]][cases.index(f'{r["case"]} {r["width"]}x{r["height"]}')] = r["fps"]
    fig, ax = plt.subplots(figsize=(9, 4.5))
    bars(ax, cases, variants, values, "frames per second")
    ax.set_title(f"{title}, {top} threads")
    return plots.save(fig, name, title)


def speedup_table(recs):
    """Each variant's frame time against the case's first variant."""
    base = {}
    rows = []
    for r in recs:
        key = (r["case"], r["width"], r["height"], r["threads"])
        base.setdefault(key, r["median_ms"])
        rows.append([r["case"], f'{r["width"]}x{r["height"]}', r["threads"], r["variant"],
                     num(r["median_ms"], 1), ratio(r["median_ms"], base[key])])
    return table(["case", "size", "threads", "variant", "median ms", "time vs first variant"], rows) + "\n"


def primary_section(report):
    """The techniques section's primary rays alone (techniques_primary.cpp)."""
    recs = records(report, "techniques_primary")
    if not recs:
        return ""
    base = {}
    rows = []
    for r in recs:
        key = (r["case"], r["width"], r["height"])
        base.setdefault(key, r["median_ms"])
        rows.append([r["case"], f'{r["width"]}x{r["height"]}', r["variant"], num(r["median_ms"]),
                     num(r["mrays"]), ratio(r["median_ms"], base[key])])
    return ("### Primary rays alone\n\n"
            "The per-frame techniques of primary rays (precompute, eye at the origin, "
            "screen-space bounds) on FastScene's primary packet query over the whole image, one "
            "thread, 16 lanes; each run also prepares the frame's terms, as a moving camera must.\n\n"
            + table(["case", "size", "variant", "ms", "Mrays/s", "time vs all on"], rows) + "\n")


def lights_plot(recs, plots):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for v in OrderedDict.fromkeys(r["variant"] for r in recs):
        pts = sorted((r["lights"], r["fps"]) for r in recs if r["variant"] == v)
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=v)
    ax.set_xlabel("lights")
    ax.set_ylabel("frames per second")
    ax.set_title("fps against the number of lights (thesis graph 4.2)")
    ax.grid(alpha=0.3)
    ax.legend()
    return plots.save(fig, "lights_fps.png", "fps against lights")


def accel_section(report, plots):
    out = ["## BVH against KD-tree\n\n",
           "FastScene built with each structure; the same primary rays and shadow rays (to the "
           "scene's first light) through each, checked against the reference tracer. The "
           "renderer's frames below have light buffers off, so that their shadow rays walk the "
           "structure too.\n\n"]
    builds = records(report, "accel", "build")
    if builds:
        out.append(table(["scene", "structure", "primitives", "build ms"],
                         [[b["case"], b["accel"], b["primitives"], num(b["build_ms"], 2)] for b in builds]))
        out.append("\n")
    rays = records(report, "accel", "rays")
    if rays:
        out.append(table(["scene", "rays", "mode", "threads", "Mrays/s", "median ms", "agree"],
                         [[r["case"], r["rays"], r["mode"], r["threads"], num(r["mrays"]),
                           num(r["median_ms"], 1), f'{100 * r["agreement"]:.3f}%'] for r in rays]))
        out.append("\n")
        cases = list(OrderedDict.fromkeys(f'{r["case"]}\n{r["rays"]}' for r in rays))
        modes = list(OrderedDict.fromkeys(r["mode"] for r in rays))
        values = {m: [None] * len(cases) for m in modes}
        for r in rays:
            values[r["mode"]][cases.index(f'{r["case"]}\n{r["rays"]}')] = r["mrays"]
        fig, ax = plt.subplots(figsize=(9, 4.5))
        bars(ax, cases, modes, values, "Mrays/s")
        ax.set_title("FastScene queries by structure")
        out.append(plots.save(fig, "accel_mrays.png", "BVH against KD-tree, Mrays/s"))
    frames = records(report, "accel", "frame")
    if frames:
        out.append("Through the renderer:\n\n" + table(FRAME_HEADER, frame_rows(frames)) + "\n")
        out.append(speedup_table(frames))
    out.append(notes(report, "accel"))
    return "".join(out)


def objects_section(report, plots):
    direct = records(report, "objects", "direct")
    frames = records(report, "objects", "frame")
    if not direct and not frames:
        return ""
    out = ["## Object count\n\n",
           "Spheres on a jittered lattice filling a fixed box, radius shrinking as N^(-1/3), fixed "
           "camera, 640x480. Build time is apart from the frame time (the renderer's first frame "
           "includes it). The renderer's frames of every count are taken in turn, one of each a "
           "round, so that the machine's changes of speed fall on all counts alike. Target: from "
           "1k to 1M spheres the frame time grows at most 4x.\n\n"]
    if direct:
        first = direct[0]["primary"]["median_ms"] + direct[0]["shadow"]["median_ms"]
        rows = []
        for d in direct:
            trace = d["primary"]["median_ms"] + d["shadow"]["median_ms"]
            rows.append([d["count"], d["primitives"], num(d["build_ms"], 1),
                         num(d["build_ms"] / (d["primitives"] / 1e6), 1), num(d["primary"]["mrays"]),
                         num(d["shadow"]["mrays"]), num(trace, 1), ratio(trace, first)])
        out.append(table(["spheres", "primitives", "build ms", "build ms/Mprim", "primary Mr/s (x16)",
                          "shadow Mr/s (x16)", "trace ms", "vs fewest"], rows) + "\n")
    if frames:
        first = frames[0]["median_ms"]
        out.append(table(["spheres", "variant", "threads", "first frame ms", "median ms", "fps", "vs fewest"],
                         [[f["count"], f["variant"], f["threads"], num(f["first_ms"], 1), num(f["median_ms"], 1),
                           num(f["fps"]), ratio(f["median_ms"], first)] for f in frames]) + "\n")
        fig, ax = plt.subplots(figsize=(7, 4.5))
        ax.plot([f["count"] for f in frames], [f["median_ms"] for f in frames], marker="o",
                label="frame (renderer)")
        if direct:
            ax.plot([d["count"] for d in direct], [d["build_ms"] for d in direct], marker="s",
                    label="build (FastScene)")
        ax.set_xscale("log")
        ax.set_yscale("log")  # build and frame times span orders of magnitude
        ax.set_xlabel("spheres")
        ax.set_ylabel("ms")
        ax.set_title("Frame time against object count")
        ax.grid(alpha=0.3)
        ax.legend()
        out.append(plots.save(fig, "objects_ms.png", "frame time against object count"))
    out.append(notes(report, "objects"))
    return "".join(out)


# --- page ----------------------------------------------------------------------

REPRODUCE = """## Reproduce

```
bash .ci/setup.sh --bench      # Embree, the Stanford bunny (glmark2-data), matplotlib
cmake -S . -B build -G Ninja && cmake --build build
build/bench/paprsek-bench --full --json bench.json
bench/stream_bench.py --json stream.json    # server and probes on loopback
bench/make_benchmarks_md.py bench.json --stream stream.json
```

`paprsek-bench --list` names the sections (`--section mesh,lights` runs some); without
`--full` it runs a short version. `--mesh FILE.obj --camera ex,ey,ez,tx,ty,tz,ux,uy,uz,fov
--light x,y,z --size WxH` compare any mesh and view against Embree. The run exits with
status 1 when a tracer disagrees with its baseline on more than 0.1% of rays.

"""

def page(report, plots, remark, stream=None):
    parts = [
        "# Benchmarks\n\n",
        "Generated by `bench/make_benchmarks_md.py` from the JSON of `paprsek-bench --full`; "
        "do not edit by hand. Variants are compared within one run; figures are medians, "
        "comparisons are ratios.\n\n",
        f"> {remark}\n\n" if remark else "",
        machine_section(report),
        REPRODUCE,
        mesh_section(report, plots),
        frames_section(report, plots, "scenes", "Scenes",
                       "The shipped scenes through `Renderer::render` with default settings. "
                       "Mr/s per kind is that kind's rays over the whole frame time.",
                       lambda r, p: variant_bars(r, p, "scenes_fps.png", "Scenes")),
        frames_section(report, plots, "techniques", "Techniques one at a time",
                       "Each thesis scene with every technique on, then with one changed.",
                       lambda r, p: speedup_table(r) + variant_bars(r, p, "techniques_fps.png", "Techniques")),
        primary_section(report),
        frames_section(report, plots, "lights", "Number of lights",
                       "Scene 2's room with 1 to 8 lights on a ring under the ceiling (the "
                       "original lights' total intensity shared out).", lights_plot),
        accel_section(report, plots),
        objects_section(report, plots),
        subsample_section(records(report, "subsample"), plots, table, notes(report, "subsample")),
        stream_section(stream and dict(stream, command=shown_command(stream["command"]))),
    ]
    return "".join(parts)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report", help="JSON written by paprsek-bench --json")
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "BENCHMARKS.md"))
    parser.add_argument("--plots", default=os.path.join(ROOT, "docs", "bench"))
    parser.add_argument("--stream", help="JSON written by bench/stream_bench.py")
    parser.add_argument("--remark", default="",
                        help="a note shown at the top, e.g. how loaded the machine was")
    args = parser.parse_args()
    with open(args.report) as f:
        report = json.load(f, object_pairs_hook=OrderedDict)
    plots = Plots(args.plots, os.path.dirname(os.path.abspath(args.out)))
    stream = None
    if args.stream:
        with open(args.stream) as f:
            stream = json.load(f)
    text = page(report, plots, args.remark, stream)
    with open(args.out, "w") as f:
        f.write(text)
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
