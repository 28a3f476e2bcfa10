"""reports/firmware.md from the runs' files (no hand-edited numbers): float / fixed / firmware per
scenario (pose RMS, p95, heading RMS, fix ratio, longest gap), the firmware against the fixed engine
frame by frame, the landmark_sequence hand-over gaps, and a plot of the three landmark_sequence
paths over the truth; the issue 10 acceptance measured."""
import argparse
import csv
import json
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ENGINES = ["float", "fixed", "firmware"]


def read_poses(path):
    rows = {}
    with open(path) as f:
        for r in csv.DictReader(f):
            ok = r["status"] == "ok"
            rows[int(r["frame"])] = (float(r["x"]), float(r["y"]), float(r["theta_deg"])) if ok else None
    return rows


def read_truth(path):
    with open(path) as f:
        return {int(r["frame"]): (float(r["x"]), float(r["y"])) for r in csv.DictReader(f)}


def gaps(poses):
    """Runs of frames without a fix after the first fix: (first_frame, length)."""
    out, start, seen = [], None, False
    for k in sorted(poses):
        if poses[k] is not None:
            if start is not None and seen:
                out.append((start, k - start))
            seen, start = True, None
        elif start is None:
            start = k
    return out


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def fmt(v, digits=2):
    return "-" if v is None else (f"{v:.{digits}f}" if isinstance(v, float) else str(v))


def table(header, rows):
    return "\n".join(["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] +
                     ["| " + " | ".join(r) + " |" for r in rows])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", required=True)
    ap.add_argument("--scenarios", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    scenarios = a.scenarios.split()
    out_dir = os.path.dirname(os.path.abspath(a.out))
    side, agree, handover_rows, checks = [], [], [], []
    for sc in scenarios:
        runs = {e: os.path.join(a.work, "runs", sc, e) for e in ENGINES}
        ev = {e: json.load(open(os.path.join(runs[e], "eval.json"))) for e in ENGINES}
        summ = {e: json.load(open(os.path.join(runs[e], "summary.json"))) for e in ENGINES}
        poses = {e: read_poses(os.path.join(runs[e], "poses.csv")) for e in ENGINES}
        for e in ENGINES:
            p = ev[e]["pose"]
            side.append([sc, e, fmt(p.get("pos_err_cm_rms")), fmt(p.get("pos_err_cm_p95")),
                         fmt(p.get("heading_err_deg_rms"), 3), fmt(100.0 * p["fix_ratio"], 1),
                         fmt(p.get("max_gap_frames")), fmt(summ[e].get("fps"), 0)])
        both = [k for k in poses["fixed"] if poses["fixed"][k] is not None and poses["firmware"].get(k) is not None]
        dpos = [100.0 * math.hypot(poses["firmware"][k][0] - poses["fixed"][k][0],
                                   poses["firmware"][k][1] - poses["fixed"][k][1]) for k in both]
        dth = [abs(wrap_deg(poses["firmware"][k][2] - poses["fixed"][k][2])) for k in both]
        over = sum(1 for p, t in zip(dpos, dth) if p > 1.0 or t > 0.2)
        both_float = [k for k in poses["float"] if poses["float"][k] is not None and poses["firmware"].get(k) is not None]
        dpos_float = [100.0 * math.hypot(poses["firmware"][k][0] - poses["float"][k][0],
                                         poses["firmware"][k][1] - poses["float"][k][1]) for k in both_float]
        dth_float = [abs(wrap_deg(poses["firmware"][k][2] - poses["float"][k][2])) for k in both_float]
        fr = {e: 100.0 * ev[e]["pose"]["fix_ratio"] for e in ENGINES}
        agree.append([sc, str(len(both)), fmt(max(dpos) if dpos else None, 3), fmt(max(dth) if dth else None, 3),
                      fmt(sorted(dpos)[len(dpos) // 2] if dpos else None, 3), str(over),
                      fmt(fr["firmware"] - fr["fixed"], 1),
                      fmt(max(dpos_float) if dpos_float else None, 3), fmt(max(dth_float) if dth_float else None, 3),
                      fmt(fr["firmware"] - fr["float"], 1)])
        checks.append((f"{sc}: firmware vs fixed within 1 cm and 0.2 deg on every frame both fix",
                       f"{over} of {len(both)} frames outside (max {fmt(max(dpos) if dpos else None, 3)} cm, "
                       f"{fmt(max(dth) if dth else None, 3)} deg)", over == 0 and len(both) > 0))
        checks.append((f"{sc}: fix ratios within 1 percentage point",
                       f"firmware {fr['firmware']:.1f} %, fixed {fr['fixed']:.1f} %", abs(fr["firmware"] - fr["fixed"]) <= 1.0))
        if sc == "fast_motion":
            checks.append(("fast_motion: firmware fixes 100 % of frames", f"{fr['firmware']:.1f} %", fr["firmware"] >= 100.0))
        if sc == "paper_path":
            p = ev["firmware"]["pose"]
            ok = p.get("pos_err_cm_rms") is not None and p["pos_err_cm_rms"] <= 0.5 and p["heading_err_deg_rms"] <= 0.15
            checks.append(("paper_path: firmware pose RMS <= 0.5 cm, heading RMS <= 0.15 deg",
                           f"{fmt(p.get('pos_err_cm_rms'), 3)} cm, {fmt(p.get('heading_err_deg_rms'), 3)} deg", ok))
        if sc == "landmark_sequence":
            for e in ENGINES:
                hand = [h["frame"] for h in summ[e].get("handovers", [])]
                g = gaps(poses[e])
                near = [n for s, n in g if any(s - 3 <= h <= s + n + 2 for h in hand)]
                handover_rows.append([e, str(len(hand)), str(max(near) if near else 0), str(max((n for _, n in g), default=0))])
                if e == "firmware":
                    checks.append(("landmark_sequence: firmware has no gap longer than 2 frames at a hand-over",
                                   f"longest gap at a hand-over {max(near) if near else 0} frames ({len(hand)} hand-overs)",
                                   (max(near) if near else 0) <= 2))
            truth = read_truth(os.path.join(a.work, "seq", sc, "truth.csv"))
            fig, (ax, ax_err) = plt.subplots(2, 1, figsize=(9, 6.5))
            ks = sorted(truth)
            # the corridor is straight: y in cm (exaggerated against x in m) so the three paths show
            ax.plot([truth[k][0] for k in ks], [100.0 * truth[k][1] for k in ks], "k-", lw=3, alpha=0.3, label="truth")
            for e, style in zip(ENGINES, ["b-", "g--", "r:"]):
                fx = sorted(k for k, v in poses[e].items() if v is not None)
                ax.plot([poses[e][k][0] for k in fx], [100.0 * poses[e][k][1] for k in fx], style, lw=1, label=e)
                ax_err.plot(fx, [100.0 * math.hypot(poses[e][k][0] - truth[k][0], poses[e][k][1] - truth[k][1]) for k in fx],
                            style, lw=1, label=e)
            for h in [h["frame"] for h in summ["firmware"].get("handovers", [])]:
                ax_err.axvline(h, color="0.7", lw=0.8)
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [cm]")
            ax.legend(loc="upper right", fontsize=8)
            ax.set_title("landmark_sequence: the three engines over the truth")
            ax_err.set_xlabel("frame (grey: the firmware's hand-overs)")
            ax_err.set_ylabel("position error [cm]")
            ax_err.legend(loc="upper right", fontsize=8)
            fig.tight_layout()
            fig.savefig(os.path.join(out_dir, "firmware_landmark_sequence.png"), dpi=110)
            plt.close(fig)
    lines = ["# Firmware: the DM6437 application against the reference", "",
             "Generated by `scripts/reports/60_firmware.sh` (`./dev reports`): every scenario rendered with",
             "default options, then `omninav run --engine float|fixed|firmware --seed 1` and `omninav eval`.",
             "`float` is the reference (algo/), `fixed` the same tracker on the C64x+ fixed-point kernels,",
             "`firmware` the DM6437 application's host build (firmware/app/ over hal/host/, poses decoded",
             "from its UART stream). frames/s is summary.json's fps on this host (the DSP's own time per frame",
             "is reports/frame_budget.md's); the firmware's host build runs its C single-threaded, the whole-frame",
             "class mask of recognition included.", "", "## Acceptance (issues 10, 13: default options)", "",
             table(["figure", "measured", "verdict"], [[c, m, "PASS" if ok else "FAIL"] for c, m, ok in checks]), "",
             "## The three engines per scenario", "",
             table(["scenario", "engine", "pos RMS [cm]", "pos p95 [cm]", "heading RMS [deg]", "fixes [%]",
                    "longest gap [frames]", "frames/s"], side), "",
             "## Firmware against the fixed engine and the float reference, frame by frame", "",
             "Over the frames where both fix: the largest and the median position difference, the largest",
             "heading difference, the frames beyond 1 cm or 0.2 deg, and the fix-ratio difference; then the",
             "same largest differences and fix-ratio difference against the float reference.", "",
             table(["scenario", "frames both fix", "max d pos [cm]", "max d heading [deg]", "median d pos [cm]",
                    "frames > 1 cm / 0.2 deg", "fix ratio firmware - fixed [pp]", "vs float: max d pos [cm]",
                    "max d heading [deg]", "fix ratio firmware - float [pp]"], agree), ""]
    if handover_rows:
        lines += ["## landmark_sequence hand-overs", "",
                  "Gaps (runs of frames without a fix) that start within 3 frames of a hand-over, per engine.", "",
                  table(["engine", "hand-overs", "longest gap at a hand-over", "longest gap anywhere"], handover_rows), "",
                  "![the three paths over the truth](firmware_landmark_sequence.png)", ""]
    open(a.out, "w").write("\n".join(lines))


if __name__ == "__main__":
    main()
