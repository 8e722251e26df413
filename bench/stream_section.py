"""The streaming section of docs/BENCHMARKS.md, from bench/stream_bench.py's JSON."""


def _table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines) + "\n"


def _verdict(ok):
    return "met" if ok else "not met"


def _rounds(share):
    """How the sharing figures were taken, with each round's aggregate rate."""
    by_round = share.get("aggregate_fps_by_round")
    if not by_round:
        return ""
    shown = "; ".join(f"{key} " + ", ".join(f"{f:.0f}" for f in rates)
                      for key, rates in by_round.items())
    return (f"; medians of {share['rounds']} rounds taking turns, frames/s per round: "
            f"{shown}")


def stream_section(stream):
    """Markdown for one stream_bench.py report (nothing when there is none)."""
    if not stream:
        return ""
    one, share = stream["one_probe"], stream["sharing"]
    latency, encode = one["latency_ms"], one["encode_ms"]
    targets = [
        ["jpeg mode, scene 2 at 1280x720, one probe: at least 60 frames/s",
         f"{one['fps']:.1f} frames/s", _verdict(one["fps"] >= 60)],
        ["camera-to-frame latency p95 at most 30 ms",
         f"p50 {latency['p50']:.1f} ms, p95 {latency['p95']:.1f} ms",
         _verdict(latency["p95"] <= 30)],
        ["JPEG encode at most 4 ms per frame",
         f"mean {encode['mean']:.2f} ms, p95 {encode['p95']:.2f} ms",
         _verdict(encode["mean"] <= 4)],
        ["4 clients at 640x480: aggregate at least 0.9x one alone",
         f"one {share['one_fps']:.1f} frames/s; four "
         + " + ".join(f"{f:.1f}" for f in share["four_fps"]) + f" = {share['ratio']:.2f}x "
         "(" + "; ".join(f"{k}: {v:.2f}x" for k, v in share["variant_ratios"].items()) + ")"
         + _rounds(share),
         _verdict(share["ratio"] >= 0.9)],
    ]
    rows = [[r["scene"], f"{r['jpeg']:,.0f}", f"{r['grid']:,.0f}", f"{r['grid'] / r['jpeg']:.2f}x",
             f"{r['asset_bytes']:,}"] for r in stream["bytes"]]
    return ("## Streaming\n\n"
            f"A real `paprsek-server` on loopback driven by `paprsek-probe` (`{stream['command']}`, "
            f"{stream['date']}, load average {stream['load_average']:.1f} at the start). "
            "Drafts with adaptive subsampling on an 80x60 base grid, interpolated fill, no "
            f"refinement, an orbiting camera sent {one['camera_rate']:.0f} times a second.\n\n"
            + _table(["target", "measured", ""], targets)
            + "\nBytes per frame at 640x480, JPEG quality 85 (grid assets are sent once per "
            "scene):\n\n"
            + _table(["scene", "JPEG", "grid", "grid / JPEG", "assets"], rows) + "\n")
