"""The adaptive subsampling section of docs/BENCHMARKS.md (paprsek-bench --section subsample).

The thesis's tables 4.1 to 4.3 beside ours, the quality figures the thesis did not take,
and the targets of the subsampling work.
"""

import matplotlib.pyplot as plt

# The thesis's figures (Pentium M 1.7 GHz, 640x480, software drawing), ../shared/THESIS.md.
THESIS_GRID_FPS = {  # table 4.3: grid -> (scene 1 fps, scene 1 tests, scene 2 fps, scene 2 tests)
    "20x15": (11, 814582, 23, 222357),
    "40x30": (11, 874892, 23, 236362),
    "80x60": (10, 1048316, 19, 321650),
    "160x120": (6, 2027669, 8, 751605),
    "320x240": (1, 8034421, 2, 2985049),
}
THESIS_PIXEL_FPS = {  # tables 4.1 (software, 80x60) and 4.2 (no subsampling): pixel size -> fps
    "spheres": {"with": (8, 14, 23), "without": (0, 1, 5)},
    "mirrors": {"with": (14, 22, 27), "without": (0, 1, 6)},
}
SCENE_NUMBER = {"spheres": 1, "mirrors": 2, "textured": 3}


def _find(recs, case, size, variant):
    for r in recs:
        if r["case"] == case and f'{r["width"]}x{r["height"]}' == size and r["variant"] == variant:
            return r
    return None


def _psnr(r):
    return "inf" if r["psnr_db"] >= 999 else f'{r["psnr_db"]:.1f}'


def _targets(recs, sizes, table):
    rows = []

    def add(what, r, shown, ok):
        if r:
            rows.append([what, shown, "met" if ok else "not met"])

    big = "1280x720" if "1280x720" in sizes else None
    if big:
        r = _find(recs, "mirrors", big, "80x60 interpolate")
        add("scene 2 at 1280x720, 80x60 interpolate: at least 120 fps", r,
            r and f'{r["fps"]:.1f} fps', r and r["fps"] >= 120)
    for size in sizes:
        for case, floor in (("mirrors", 38), ("textured", 32)):
            r = _find(recs, case, size, "80x60 interpolate")
            ids = _find(recs, case, size, "80x60 interpolate ids-only")
            traced = _find(recs, case, size, "80x60 interpolate edges traced")
            streamed = _find(recs, case, size, "80x60 interpolate grid only")
            shown = r and (f'{r["speedup"]:.2f}x at {_psnr(r)} dB'
                           + (f' (grid only, as grid mode streams it: {streamed["speedup"]:.2f}x)'
                              if streamed else "")
                           + (f' (ids only: {ids["speedup"]:.2f}x at {_psnr(ids)} dB)' if ids else "")
                           + (f' (edges traced: {traced["speedup"]:.2f}x at {_psnr(traced)} dB)'
                              if traced else ""))
            add(f"scene {SCENE_NUMBER[case]} at {size}, 80x60 interpolate with the contrast split: "
                f"at least 7x full quality's fps at {floor} dB or more", r, shown,
                r and r["speedup"] >= 7 and r["psnr_db"] >= floor)
        r = _find(recs, "mirrors", size, "80x60 exact to the pixel")
        add(f"scene 2 at {size}, 80x60 to the pixel, exact fill, edges traced: at least 2x faster",
            r, r and f'{r["speedup"]:.2f}x ({r["pixels_within_1"] * 100:.3f}% of pixels within 1/255)',
            r and r["speedup"] >= 2)
    if not rows:
        return ""
    return table(["target", "measured", ""], rows) + "\n"


def _thesis_grid_table(recs, table):
    rows = []
    for grid, (fps1, tests1, fps2, tests2) in THESIS_GRID_FPS.items():
        ours = [_find(recs, case, "640x480", f"{grid} interpolate") for case in ("spheres", "mirrors")]
        if not all(ours):
            continue
        rows.append([grid, fps1, f'{ours[0]["fps"]:.0f}', f"{tests1:,}", f'{ours[0]["intersection_tests"]:,}',
                     fps2, f'{ours[1]["fps"]:.0f}', f"{tests2:,}", f'{ours[1]["intersection_tests"]:,}'])
    if not rows:
        return ""
    return ("Table 4.3 of the thesis, grid size against fps and intersection tests per frame, "
            "beside ours (640x480, interpolated fill; the thesis counted tests its own way):\n\n"
            + table(["grid", "scene 1 fps, thesis", "ours", "scene 1 tests, thesis", "ours",
                     "scene 2 fps, thesis", "ours", "scene 2 tests, thesis", "ours"], rows) + "\n")


def _thesis_pixel_table(recs, table):
    rows = []
    for case, thesis in THESIS_PIXEL_FPS.items():
        with_grid = [_find(recs, case, "640x480", v) for v in
                     ("80x60 interpolate", "pixel 2x2 + 80x60 interpolate", "pixel 4x4 + 80x60 interpolate")]
        without = [_find(recs, case, "640x480", v) for v in ("full quality", "pixel 2x2", "pixel 4x4")]
        if not all(with_grid) or not all(without):
            continue
        for label, theirs, ours in (("80x60", thesis["with"], with_grid), ("off", thesis["without"], without)):
            rows.append([f"{SCENE_NUMBER[case]}", label]
                        + [f"{t} / {o['fps']:.0f}" for t, o in zip(theirs, ours)])
    if not rows:
        return ""
    return ("Tables 4.1 and 4.2 of the thesis, fps by pixel size with subsampling (software "
            "drawing) and without, as thesis / ours (640x480):\n\n"
            + table(["scene", "subsampling", "1x1", "2x2", "4x4"], rows) + "\n")


def _quality_plot(recs, size, plots):
    chosen = [r for r in recs if f'{r["width"]}x{r["height"]}' == size and r["variant"] != "full quality"]
    if not chosen:
        return ""
    fig, ax = plt.subplots(figsize=(8, 5))
    for case in dict.fromkeys(r["case"] for r in chosen):
        pts = [r for r in chosen if r["case"] == case]
        ax.scatter([r["speedup"] for r in pts], [min(r["psnr_db"], 80) for r in pts], label=case)
    ax.axvline(7, color="grey", linestyle=":", linewidth=1)
    ax.set_xscale("log")
    ax.set_xlabel("speed-up over full quality (fps ratio)")
    ax.set_ylabel("PSNR against full quality, dB")
    ax.set_title(f"Adaptive subsampling at {size}: every grid, fill and pixel size")
    ax.grid(alpha=0.3)
    ax.legend()
    return plots.save(fig, f"subsample_quality_{size}.png", f"PSNR against speed-up, {size}")


def subsample_section(recs, plots, table, notes_text):
    """Markdown for the subsample section's records (nothing when there are none)."""
    if not recs:
        return ""
    sizes = list(dict.fromkeys(f'{r["width"]}x{r["height"]}' for r in recs))
    rows = [[r["case"], f'{r["width"]}x{r["height"]}', r["variant"], f'{r["median_ms"]:.2f}',
             f'{r["fps"]:.1f}', f'{r["speedup"]:.2f}x', r["samples"] or "-", f'{r["pixels_traced"]:,}',
             f'{r["intersection_tests"]:,}', _psnr(r), f'{r["ssim"]:.4f}',
             f'{100 * r["pixels_within_1"]:.3f}%', r["objects_missed"]] for r in recs]
    out = ["## Adaptive subsampling\n\n",
           "The thesis scenes through `Renderer::render` with subsampling (thesis 3.2.1) against "
           "the same frame at full quality: every grid size with interpolated and exact fill (the "
           "default depth, one split below a base cell), 80x60 split down to the pixel, and the "
           "thesis's pixel sizes. Quality is the subsampled frame against the full-quality one: "
           "PSNR, SSIM, the pixels within 1/255 and the objects seen at full quality that the grid "
           "missed. `ids-only` turns the contrast split off and traces every edge cell (the thesis's "
           "cell test); `edges traced` keeps the split but traces every cell mixed at the depth "
           "limit (`edgeContrast` 0) rather than interpolating those whose corner colours agree. "
           "`grid only` is the frame as grid mode streams it: the server fills only the traced "
           "cells' pixels and the viewer draws the rest (its quality is that of the grid's "
           "reconstruction, the picture the viewer shows).\n\n",
           _targets(recs, sizes, table),
           _thesis_grid_table(recs, table),
           _thesis_pixel_table(recs, table),
           table(["scene", "size", "variant", "median ms", "fps", "speed-up", "samples",
                  "pixels traced", "isect tests", "PSNR dB", "SSIM", "within 1/255", "missed"], rows),
           "\n"]
    out += [_quality_plot(recs, size, plots) for size in sizes]
    out.append(notes_text)
    return "".join(out)
