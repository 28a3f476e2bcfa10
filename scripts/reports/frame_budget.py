#!/usr/bin/env python3
"""The sweep and kernel part of reports/frame_budget.md (appended after firmware_budget_report.py's
part) from `omninav budget --sweep` and `omninav cycles` JSON: what the firmware costs per track on
rendered scenes with N landmarks in view, the fit, how many tracks hold 25 frames/s, the memory
(L2, the DDR2 page store) and the 256-track point (measured when the sweep ran it); the kernel cycle model and its calibration. Every number comes from the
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
        row = sorted((p for p in sweep["points"] if p["particles"] == particles and p["steady_frames"]),
                     key=lambda p: p["tracks"])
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
    c, fit, mem, big = sweep["config"], sweep["fit"], sweep["memory"], sweep["tracks_256_100_particles"]
    mhz = c["cpu_mhz"]
    at_25 = sweep["tracks_at_25fps_100_particles"]
    lines = ["# Sweep: what the firmware costs per track", "",
             f"`omninav budget --sweep --tracks {','.join(map(str, c['tracks']))} --sweep-particles "
             f"{','.join(map(str, c['particles']))} --frames {c['frames']}`: the firmware in the loop (the same run as "
             f"`budget --input`) on rendered scenes with N landmarks in view ({c['scene']}); a steady frame is "
             f"{c['steady_frame']}; its work is its kernels, other code and stalls in cycles (the time from the VD to "
             "the frame's start is latency, not work: after a dropped frame the firmware can start frames late). The synthetic frame loop that used to answer this "
             "(`systemc_model/tracker_frame_loop.cpp`) is gone: it disagreed with the firmware (0.21 vs 0.89 ms).", "",
             "| tracks | particles | steady frames | steady frame work p50 (k cycles) | VD to frame end p50 / max (ms) | steady latency p50 (ms) | reseeding frames, their work p50 (k cycles) | frames dropped (all frames) | tracks acquired from frame, frames with fewer after | poses vs truth after (max cm / deg) | worst frame |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for p in sweep["points"]:
        w = p["worst_frame"]
        sp, sl = p["steady_processing_ms"], p["steady_latency_ms"]
        steady = (f"{p['steady_cycles_p50'] / 1e3:.0f} | {sp['p50']:.3f} / {sp['max']:.3f} | {sl['p50']:.3f}"
                  if p['steady_frames'] else "- | - | -")
        lines.append(f"| {p['tracks']} | {p['particles']} | {p['steady_frames']} of {p['frames']} | "
                     f"{steady} | {p['reseed_frames']}" +
                     (f", {p['reseed_cycles_p50'] / 1e3:.0f}" if p['reseed_cycles_p50'] is not None else "") +
                     f" | {p['frames_dropped']} | {p['tracks_acquired']} from {p['first_frame_acquired']}, {p['frames_with_fewer_tracks_after']} | "
                     + (f"{p['poses']['max_position_error_cm']:.1f} / {p['poses']['max_heading_error_deg']:.2f}"
                        if p['poses']['max_position_error_cm'] is not None else "none") +
                     f" | {w['frame']} ({w['work']}, {w['latency_ms']:.1f} ms) |")
    ppc = fit["per_track_particle_cycles"]
    dropping = [f"{p['tracks']} x {p['particles']}" for p in sweep["points"] if p["frames_dropped"]]
    reseeding = [f"{p['reseed_cycles_p50'] / 1e3:.0f} k cycles ({p['tracks']} x {p['particles']})"
                 for p in sweep["points"] if p["reseed_cycles_p50"] is not None]
    lines += ["", "![sweep](frame_budget_sweep.png)", "",
              f"Fit ({fit['model']}, least squares over the {fit['samples']} points' median steady frames' work, worst point "
              f"{fit['max_residual_pct']:.1f}% off): fixed **{fit['fixed_cycles']}** cycles, per track "
              f"**{fit['per_track_cycles']}**" + (f" + **{ppc:.0f}** per particle" if ppc is not None else "") +
              " (residuals: " + ", ".join(f"{r['tracks']:.0f} x {r['particles']:.0f} {r['residual_pct']:+.1f}%" for r in fit["residuals"]) + ")" +
              f"; at 100 particles **{fit['per_track_cycles_at_100_particles']}** cycles "
              f"({fit['per_track_cycles_at_100_particles'] / mhz / 1e3:.3f} ms) per track.", "",
              f"- **Tracks x 100 particles that hold 25 frames/s** (a steady frame within "
              f"{sweep['frame_cycles_at_25fps']} cycles, 40 ms at {mhz:.0f} MHz): **{at_25}**, from the fit "
              f"(points run: {', '.join(map(str, c['tracks']))} tracks). Neither recognition nor reseeding "
              "frames are in it (table above): recognition searches the waiting colours over the whole frame, "
              "as many a frame as its share allows (TUNING_RECOGNITION_BUDGET_PX)" +
              (" and drops the frame after it at " + ", ".join(dropping) if dropping else ", and no point dropped a frame") +
              ("; a frame in which trackers reseed costs " + ", ".join(reseeding) if reseeding else "; no tracker reseeded") +
              "."]
    if "tracker_bytes_per_track" in mem:
        lines.append(f"- **Memory** (the firmware's C64x+ ELF): one tracker's state is {mem['tracker_bytes_per_track']} B; "
                     f"{mem['tracks_built']} built, {mem['resident_tracks_in_l2']} of them resident in L2, the others' "
                     f"states in the DDR2 page store ({mem['ddr2_page_store_used_bytes']} of {mem['ddr2_page_store_bytes']} B) "
                     f"with {mem['tracker_copies_in_l2']} working copies in L2; the image uses {mem['l2_used_bytes']} of {mem['l2_bytes']} B of L2 "
                     f"({mem['note']}).")
    else:
        lines.append(f"- Memory: not measured ({mem['note']}).")
    if big and not big["estimate"]:
        ms = big["ms"]
        tms = big["tracking_ms"]
        lines.append(f"- **256 tracks x 100 particles** (issue 12 asks that they hold 25 frames/s), MEASURED: "
                     f"{big['tracks_acquired']} of 256 acquired (from frame {big['first_frame_acquired']}); every frame "
                     f"after acquisition ({big['frames_after_acquisition']} frames) p50 / p99 / max **{ms['p50']:.1f} / "
                     f"{ms['p99']:.1f} / {ms['max']:.1f} ms** of work, less recognition **{tms['p50']:.1f} / "
                     f"{tms['p99']:.1f} / {tms['max']:.1f} ms**, {big['frames_dropped_after']} dropped after "
                     f"acquisition ({big['frames_dropped']} in the whole run), {big['frames_with_fewer_tracks_after']} "
                     f"frames with fewer tracks: {'holds' if big['holds_25fps'] else 'does NOT hold'} 25 frames/s. "
                     f"{big['note']}.")
    elif big:
        lines.append(f"- **256 tracks x 100 particles** (issue 12 asks that they hold 25 frames/s): **{big['cycles']}** "
                     f"cycles, **{big['ms']:.1f} ms** a steady frame: "
                     f"{'holds' if big['holds_25fps'] else 'does NOT hold'} 25 frames/s. {big['note']}.")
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
