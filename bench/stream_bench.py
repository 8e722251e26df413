#!/usr/bin/env python3
"""Streaming benchmark: a real paprsek-server driven by real paprsek-probes.

Measures what the render-server issue targets, on loopback: frames per
second, camera-to-frame latency and JPEG encode time for one probe; bytes
per frame in jpeg and grid mode for each thesis scene; and the aggregate
pixel rate of four probes at once against one alone. Writes JSON for
bench/make_benchmarks_md.py (--stream) and prints a summary.
"""

import argparse
import json
import os
import socket
import subprocess
import sys
import time
from contextlib import contextmanager

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
THESIS_SCENES = ["spheres", "mirrors", "textured"]
# The draft settings: adaptive subsampling, 80x60 base grid,
# interpolated fill, no refinement (so every frame is a draft).
DRAFT = ["subsample=true", "grid_width=80", "grid_height=60", "fill=interpolate",
         "refinement=false"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextmanager
def server(build, threads, extra=()):
    port = free_port()
    proc = subprocess.Popen([os.path.join(build, "server", "paprsek-server"), "--port", str(port),
                             "--threads", str(threads), "--log-level", "warn", *extra],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 10
        while time.monotonic() < deadline:
            try:
                socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
                break
            except OSError:
                if proc.poll() is not None:
                    raise RuntimeError("paprsek-server exited: " + proc.stderr.read())
                time.sleep(0.05)
        yield port
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def probe_command(build, port, scene, size, mode, seconds=None, frames=None, rate=60):
    cmd = [os.path.join(build, "server", "paprsek-probe"), "--port", str(port), "--scene", scene,
           "--size", size, "--quality", "85", "--mode", mode, "--path", "orbit", "--period", "8",
           "--rate", str(rate), "--json"]
    for s in DRAFT:
        cmd += ["--set", s]
    if seconds:
        cmd += ["--seconds", str(seconds), "--frames", "1000000"]
    if frames:
        cmd += ["--frames", str(frames)]
    return cmd


def run_probes(commands):
    """Runs the probes at once; returns their JSON reports."""
    procs = [subprocess.Popen(c, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for c in commands]
    reports = []
    for p, c in zip(procs, commands):
        out, err = p.communicate(timeout=300)
        if p.returncode != 0:
            raise RuntimeError(" ".join(c) + " failed: " + err + out)
        reports.append(json.loads(out))
    return reports


def one_probe(args):
    """Scene 2 at 1280x720 in jpeg mode: fps, latency, encode time."""
    with server(args.build, args.threads) as port:
        r = run_probes([probe_command(args.build, port, "mirrors", "1280x720", "jpeg",
                                      seconds=args.seconds, rate=args.rate)])[0]
    return {"scene": "mirrors", "size": "1280x720", "camera_rate": args.rate,
            "fps": r["fps"], "frames": r["frames"], "latency_ms": r["latency_ms"],
            "encode_ms": r["encode_ms"], "render_ms": r["render_ms"],
            "bytes_per_frame": r["bytes_per_frame"]}


def bytes_by_scene(args):
    """Bytes per frame at 640x480 in each mode, the same orbit for both."""
    rows = []
    with server(args.build, args.threads) as port:
        for scene in THESIS_SCENES:
            row = {"scene": scene}
            for mode in ("jpeg", "grid"):
                r = run_probes([probe_command(args.build, port, scene, "640x480", mode,
                                              frames=args.bytes_frames)])[0]
                row[mode] = r["bytes_by_mode"][mode]["mean"]
                if mode == "grid":
                    row["asset_bytes"] = r["asset_bytes"]
            rows.append(row)
    return rows


def sharing(args):
    """Aggregate delivered pixel rate of four probes against one alone: with
    the server's default number of frames rendered at once (two per render
    thread), with one per thread, and with one at a time. The set-ups take
    turns for --rounds rounds and each is the median of its rounds: the
    machine's speed drifts by more than the differences measured."""
    size = "640x480"

    def command(port):
        return probe_command(args.build, port, "mirrors", size, "jpeg", seconds=args.seconds,
                             rate=args.rate)

    setups = {"one": (1, ()), "four": (4, ()),
              "four, one frame per render thread": (4, ("--frames-at-once", str(args.threads))),
              "four, one frame at a time": (4, ("--frames-at-once", "1"))}
    rounds = {key: [] for key in setups}
    for _ in range(args.rounds):
        for key, (probes, extra) in setups.items():
            with server(args.build, args.threads, extra) as port:
                rounds[key].append([r["fps"] for r in run_probes([command(port)] * probes)])
    # Each set-up's round with the median aggregate rate.
    median = {key: sorted(rs, key=sum)[len(rs) // 2] for key, rs in rounds.items()}
    one = sum(median["one"])
    return {"scene": "mirrors", "size": size, "rounds": args.rounds,
            "one_fps": one, "four_fps": median["four"],
            "ratio": sum(median["four"]) / one if one else 0,
            "variant_ratios": {key: sum(median[key]) / one if one else 0
                               for key in setups if key.startswith("four, ")},
            "aggregate_fps_by_round": {key: [sum(r) for r in rs] for key, rs in rounds.items()}}


def summary(result):
    one, share = result["one_probe"], result["sharing"]
    lines = [
        f"jpeg 1280x720 mirrors: {one['fps']:.1f} frames/s, latency p50 "
        f"{one['latency_ms']['p50']:.1f} ms p95 {one['latency_ms']['p95']:.1f} ms, encode mean "
        f"{one['encode_ms']['mean']:.2f} ms p95 {one['encode_ms']['p95']:.2f} ms",
        f"4 clients 640x480: one {share['one_fps']:.1f} frames/s; four "
        + ", ".join(f"{f:.1f}" for f in share["four_fps"])
        + f" = {share['ratio']:.2f}x ("
        + "; ".join(f"{k}: {v:.2f}x" for k, v in share["variant_ratios"].items()) + ")"]
    for row in result["bytes"]:
        lines.append(f"bytes/frame {row['scene']}: jpeg {row['jpeg']:.0f}, grid {row['grid']:.0f} "
                     f"({row['grid'] / row['jpeg']:.2f}x), assets {row['asset_bytes']}")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="build folder")
    parser.add_argument("--json", default="stream.json", help="where to write the report")
    parser.add_argument("--seconds", type=float, default=8, help="length of each timed run")
    parser.add_argument("--rate", type=float, default=60, help="camera messages per second")
    parser.add_argument("--bytes-frames", type=int, default=20, help="frames per bytes run")
    parser.add_argument("--threads", type=int, default=2, help="server render threads")
    parser.add_argument("--rounds", type=int, default=5, help="rounds of the sharing runs")
    args = parser.parse_args()
    started = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    result = {"date": started, "load_average": os.getloadavg()[0],
              "command": " ".join(["bench/stream_bench.py"] + sys.argv[1:]),
              "one_probe": one_probe(args), "sharing": sharing(args),
              "bytes": bytes_by_scene(args)}
    with open(args.json, "w") as f:
        json.dump(result, f, indent=2)
    print(summary(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
