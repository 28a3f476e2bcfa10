#!/usr/bin/env python3
"""The sweep and kernel part of reports/frame_budget.md (appended after firmware_budget_report.py's
part) from `omninav budget --sweep` and `omninav cycles` JSON: what the firmware costs per track on
rendered scenes with N landmarks in view, the fit, how many tracks hold 25 frames/s, the L2 limit
and the 256-track estimate; the kernel cycle model and its calibration. Every number comes from the
JSON."""
import argparse
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(path) as f:
        return json.load(f)


def sweep_plot(sweep, png):
    fit = sweep["fit"]
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for particles in sorted({p["particles"] for p in sweep["points"]}):
        row = sorted((p for p in sweep["points"] if p["particles"] == particles), key=lambda p: p["tracks"])
        xs = [p["tracks"] for p in row]
        ax.plot(xs, [p["steady_cycles_p50"] / 1e3 for p in row], "o", label=f"{particles} particles (median steady frame's work)")
        slope = fit["per_track_cycles"] + particles * (fit["per_track_particle_cycles"] or 0.0)
        ax.plot([0, max(xs)], [fit["fixed_cycles"] / 1e3, (fit["fixed_cycles"] + max(xs) * slope) / 1e3], "--",
                linewidth=0.8)
    ax.set_xlabel("tracks (landmarks in view, all tracked)")
    ax.set_ylabel("k cycles of work per steady frame (594 MHz)")
    ax.set_title("The firmware in the loop: a steady frame's cycles against its tracks, and the fit")
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def sweep_section(sweep):
    c, fit, l2, big = sweep["config"], sweep["fit"], sweep["l2"], sweep["tracks_256_100_particles"]
    mhz = c["cpu_mhz"]
    at_25 = sweep["tracks_at_25fps_100_particles"]
    lines = ["# Sweep: what the firmware costs per track", "",
             f"`omninav budget --sweep --tracks {','.join(map(str, c['tracks']))} --sweep-particles "
             f"{','.join(map(str, c['particles']))} --frames {c['frames']}`: the firmware in the loop (the same run as "
             f"`budget --input`) on rendered scenes with N landmarks in view ({c['scene']}); a steady frame is "
             f"{c['steady_frame']}; its work is its kernels, other code and stalls in cycles (the time from the VD to "
             "the frame's start is latency, not work: after a dropped frame the firmware can start frames late). The synthetic frame loop that used to answer this "
             "(`systemc_model/tracker_frame_loop.cpp`) is gone: it disagreed with the firmware (0.21 vs 0.89 ms).", "",
             "| tracks | particles | steady frames | steady frame work p50 (k cycles) | VD to frame end p50 / max (ms) | steady latency p50 (ms) | reseeding frames, their work p50 (k cycles) | frames dropped (all frames) | worst frame |",
             "|---|---|---|---|---|---|---|---|---|"]
    for p in sweep["points"]:
        w = p["worst_frame"]
        sp, sl = p["steady_processing_ms"], p["steady_latency_ms"]
        lines.append(f"| {p['tracks']} | {p['particles']} | {p['steady_frames']} of {p['frames']} | "
                     f"{p['steady_cycles_p50'] / 1e3:.0f} | {sp['p50']:.3f} / {sp['max']:.3f} | "
                     f"{sl['p50']:.3f} | {p['reseed_frames']}" +
                     (f", {p['reseed_cycles_p50'] / 1e3:.0f}" if p['reseed_cycles_p50'] is not None else "") +
                     f" | {p['frames_dropped']} | {w['frame']} ({w['work']}, {w['latency_ms']:.1f} ms) |")
    ppc = fit["per_track_particle_cycles"]
    dropping = [f"{p['tracks']} x {p['particles']}" for p in sweep["points"] if p["frames_dropped"]]
    reseeding = [f"{p['reseed_cycles_p50'] / 1e3:.0f} k cycles ({p['tracks']} x {p['particles']})"
                 for p in sweep["points"] if p["reseed_cycles_p50"] is not None]
    lines += ["", "![sweep](frame_budget_sweep.png)", "",
              f"Fit ({fit['model']}, least squares over the {fit['samples']} points' median steady frames' work, worst point "
              f"{fit['max_residual_pct']:.1f}% off): fixed **{fit['fixed_cycles']}** cycles, per track "
              f"**{fit['per_track_cycles']}**" + (f" + **{ppc:.0f}** per particle" if ppc is not None else "") +
              f"; at 100 particles **{fit['per_track_cycles_at_100_particles']}** cycles "
              f"({fit['per_track_cycles_at_100_particles'] / mhz / 1e3:.3f} ms) per track.", "",
              f"- **Tracks x 100 particles that hold 25 frames/s** (a steady frame within "
              f"{sweep['frame_cycles_at_25fps']} cycles, 40 ms at {mhz:.0f} MHz): **{at_25}**, from the fit "
              "(extrapolated beyond the firmware's FW_MAX_TRACKS = 8 that were run). Neither recognition nor reseeding "
              "frames are in it (table above): the first frame recognizes every landmark over the whole frame" +
              (" and drops the frame after it at " + ", ".join(dropping) if dropping else ", and no point dropped a frame") +
              ("; a frame in which trackers reseed costs " + ", ".join(reseeding) if reseeding else "; no tracker reseeded") +
              "."]
    if "tracker_bytes_per_track" in l2:
        lines.append(f"- **L2 limit**: one tracker's state is {l2['tracker_bytes_per_track']} B (fw_trackers in the "
                     f"firmware's C64x+ ELF / {l2['tracks_built']}); the image uses {l2['l2_used_bytes']} of "
                     f"{l2['l2_bytes']} B of L2 with {l2['tracks_built']} built, so about **{l2['tracks_fit_estimate']}** "
                     f"tracks fit in L2 ({l2['note']}).")
    else:
        lines.append(f"- L2 limit: not measured ({l2['note']}).")
    if big:
        lines.append(f"- **256 tracks x 100 particles** (issue 12 asks that they hold 25 frames/s): **{big['cycles']}** "
                     f"cycles, **{big['ms']:.1f} ms** a steady frame: "
                     f"{'holds' if big['holds_25fps'] else 'does NOT hold'} 25 frames/s. Their state does not fit in "
                     f"L2: paged between DDR2 and L2 by EDMA it is {big.get('paging_bytes_per_frame', 0) / 1e6:.2f} MB a "
                     f"frame, {big.get('paging_ms_at_ddr2_peak', 0):.2f} ms of DDR2 at its peak. {big['note']}.")
    lines.append("")
    return lines


def kernel_sections(cycles):
    lines = ["# Kernel cycle model", "",
             f"Call overhead {cycles['call_overhead_cycles']} cycles, loop setup {cycles['loop_setup_cycles']} cycles; "
             "ii = max(resource bound, recurrence bound); the bound column is the units' physical limit "
             "(operations / units, no pipeline fill, no recurrence). Per kernel against its bound: reports/kernels.md.", "",
             "| kernel | sizes | calls / landmark | modelled cycles | physical bound | loops (ii / resource bound / recurrence bound / stages) |",
             "|---|---|---|---|---|---|"]
    for k in cycles["kernels"]:
        loops = "; ".join(f"{l['name']}: {l['ii']} / {l['resource_bound']:.2f} / {l['recurrence_bound']} / {l['stages']}"
                          for l in k["loops"])
        lines.append(f"| {k['name']} | {k['sizes']} | {k['calls_per_landmark']} | {k['modelled_cycles']} | "
                     f"{k['bound_cycles']:.0f} | {loops} |")
    lines += ["", "Calibration against TI's published cycle counts (the same tables, latencies and rules):", "",
              "| kernel | published | predicted | bound | error |", "|---|---|---|---|---|"]
    for p in cycles["calibration"]:
        lines.append(f"| {p['name']} | {p['published_cycles']} | {p['predicted_cycles']} | {p['bound_cycles']:.0f} | {p['error_pct']:+.1f}% |")
    return lines


def assumptions(sweep):
    lines = ["", "# Assumptions (no primary source found: parameters marked ASSUMPTION)", ""]
    for name, p in sweep["config"]["parameters"].items():
        if "ASSUMPTION" in p["source"]:
            lines.append(f"- `{name}` = {p['value']:g} {p['unit']}: {p['source']}")
    lines.append("")
    return lines


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cycles", required=True, help="omninav cycles --json")
    ap.add_argument("--sweep", required=True, help="omninav budget --sweep's budget.json")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    cycles, sweep = load(args.cycles), load(args.sweep)
    sweep_plot(sweep, os.path.join(args.out, "frame_budget_sweep.png"))
    lines = sweep_section(sweep) + kernel_sections(cycles) + assumptions(sweep)
    with open(os.path.join(args.out, "frame_budget.md"), "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
