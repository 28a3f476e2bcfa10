"""reports/tracking.md from the tools' JSON and CSV (no hand-edited numbers).

Inputs (written by 20_tracking.sh): <work>/seq/<scenario>/truth_landmarks.csv and, per tracker,
<work>/runs/<scenario>/<tracker>/{eval.json,summary.json,tracks.csv}.
Outputs: the Markdown report, tracking_trajectories.png (Fig. 12 style: estimated vs true image
trajectories on fast_motion) and tracking_center_error.png (centre error over frames).
"""
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CORRECT_RADIUS_PX = 10.0  # host_ref/eval/tracking_metrics.hpp kCorrectRadiusPx


def load_json(path):
    with open(path) as f:
        return json.load(f)


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def fmt(value, digits=2):
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def table(rows, header):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def truth_by_landmark(path):
    truth = {}
    for r in read_csv(path):
        truth.setdefault(int(r["id"]), {})[int(r["frame"])] = (float(r["cu"]), float(r["cv"]), r["visible"] == "1")
    return truth


def tracks_by_landmark(path):
    tracks = {}
    for r in read_csv(path):
        tracks.setdefault(int(r["id"]), {})[int(r["frame"])] = (float(r["u"]), float(r["v"]), r["status"])
    return tracks


def plot_trajectories(work, scenario, trackers, out_png):
    truth = truth_by_landmark(os.path.join(work, "seq", scenario, "truth_landmarks.csv"))
    ids = sorted(truth)
    fig, axes = plt.subplots(1, len(ids), figsize=(6 * len(ids), 5), squeeze=False)
    for ax, lid in zip(axes[0], ids):
        frames = sorted(truth[lid])
        ax.plot([truth[lid][f][0] for f in frames], [truth[lid][f][1] for f in frames], "k-", lw=2.5, label="truth")
        for name, style in trackers:
            tracks = tracks_by_landmark(os.path.join(work, "runs", scenario, name, "tracks.csv")).get(lid, {})
            pts = [(tracks[f][0], tracks[f][1]) for f in sorted(tracks) if tracks[f][2] == "ok"]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], style, ms=3, lw=1, label=name)
        ax.set_title(f"{scenario}: landmark {lid} image trajectory")
        ax.set_xlabel("u (pixel)")
        ax.set_ylabel("v (pixel)")
        ax.invert_yaxis()
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_png, dpi=90)
    plt.close(fig)


def plot_center_error(work, scenarios, trackers, out_png):
    fig, axes = plt.subplots(len(scenarios), 1, figsize=(11, 3.2 * len(scenarios)), squeeze=False)
    for ax, scenario in zip(axes[:, 0], scenarios):
        truth = truth_by_landmark(os.path.join(work, "seq", scenario, "truth_landmarks.csv"))
        for name, style in trackers:
            tracks = tracks_by_landmark(os.path.join(work, "runs", scenario, name, "tracks.csv"))
            frames, errors = [], []
            for lid, rows in tracks.items():
                for f, (u, v, status) in rows.items():
                    t = truth.get(lid, {}).get(f)
                    if t and t[2] and status == "ok":
                        frames.append(f)
                        errors.append(((u - t[0]) ** 2 + (v - t[1]) ** 2) ** 0.5)
            order = sorted(range(len(frames)), key=lambda i: frames[i])
            ax.plot([frames[i] for i in order], [errors[i] for i in order], style.rstrip("-:"), ms=2, label=name)
        ax.set_yscale("symlog", linthresh=1.0)
        ax.axhline(CORRECT_RADIUS_PX, color="grey", lw=0.8, ls="--")
        ax.set_title(f"{scenario}: centre error per frame and landmark (tracked frames only)")
        ax.set_xlabel("frame")
        ax.set_ylabel("px")
        ax.legend(fontsize=8, ncol=4, markerscale=3)
    fig.tight_layout()
    fig.savefig(out_png, dpi=80)
    plt.close(fig)


def previous_figures(path):
    """{(scenario, tracker): (centre err mean, prec@5px)} from the report this run replaces (its
    per-scenario tables), so the new tables show the figures before this regeneration beside them."""
    figures, scenario, header = {}, None, []
    if not os.path.exists(path):
        return figures
    with open(path) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if line.startswith("## "):
                scenario, header = line[3:].split(" (")[0].strip(), []
            elif line.startswith("| tracker"):
                header = cells
            elif scenario and header and line.startswith("| ") and len(cells) == len(header):
                if "centre err mean px" in header and "prec@5px" in header:
                    figures[(scenario, cells[0])] = (cells[header.index("centre err mean px")],
                                                     cells[header.index("prec@5px")])
    return figures
    with open(path) as f:
        for line in f:
            if line.startswith("## "):
                scenario = line[3:].split(" (")[0].strip()
            elif scenario and line.startswith("| ") and not line.startswith("| tracker"):
                cells = [c.strip() for c in line.strip().strip("|").split("|")]
                if len(cells) >= 5:
                    figures[(scenario, cells[0])] = (cells[1], cells[4])
    return figures


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--scenarios", nargs="+", required=True)
    ap.add_argument("--trackers", nargs="+", required=True)
    ap.add_argument("--real-footage", help="Markdown section from real_footage.py, put in as it is")
    ap.add_argument("--previous", help="the report whose figures the prev columns show (default: --out as it is)")
    args = ap.parse_args()
    previous = previous_figures(args.previous or args.out)

    results = {}
    for s in args.scenarios:
        for t in args.trackers:
            run = os.path.join(args.work, "runs", s, t)
            results[(s, t)] = (load_json(os.path.join(run, "eval.json")), load_json(os.path.join(run, "summary.json")))

    out_dir = os.path.dirname(os.path.abspath(args.out))
    lines = ["# Tracking: FMEPF vs the conventional PF vs OpenCV trackers", ""]
    lines += [
        "Generated by `./dev reports` (scripts/reports/20_tracking.sh, tracking_report.py) from `omninav render`,",
        "`omninav run` and `omninav eval --json`; no number here is typed by hand.",
        "",
        "Every scenario is rendered once; every tracker then runs on the same frames inside the same navigator",
        "(`omninav run --tracker T`), so every track starts from the same recognition (region of feature shift)",
        "and a lost track goes back to it. FMEPF-N / PF-N: N particles per landmark. OpenCV trackers (CSRT, KCF,",
        "legacy MOSSE, CamShift) get each frame converted from UYVY to BGR inside their update, counted in",
        "their time. `fps` is frames per CPU second of the navigator pipeline (recognition + tracking of every",
        "landmark + localization), measured as process CPU time (all threads, so OpenCV's worker threads count",
        "against it; a loaded shared machine does not distort it), file I/O excluded.",
        "",
        "Every tracker runs at default options: `--window auto` (each track's window fitted to its landmark's",
        "blob, 5/4 of its extent, and refitted as the image grows or shrinks, tuning/window_size_rule.h), except",
        "fmepf-100-w16 (`--window 16`, the earlier default, sized for the rendered 0.2 m landmarks 8-22 px",
        "across; the firmware's window). The PAL scenarios (pal_turn_in_place, pal_drive) have landmarks 30-50",
        "px across; size_sweep one growing from ~12 to 60 px.",
        "",
        "Every tracker goes through the same validity test (algo/tracking/validated_tracker.hpp): the colour",
        "score of its box against the model learned at init (min of Bhattacharyya rho and the foreground",
        "ratio; the FMEPF and PF compute this very score themselves), the box kept inside the frame, and a",
        "tracker's own \"lost\" kept. A frame that fails it is not `ok`, and the landmark goes back to",
        "recognition, for the OpenCV baselines as for the FMEPF.",
        "",
        "paper_table2 is 8 static poses of 5 frames each with a jump between them: every jump sends every",
        "tracker back to recognition, which then dominates the frame time of all trackers alike.",
        "",
        "With --window auto a valid track's centre is the mean-shifted centroid of its colour class's members",
        "in the window (multi_landmark_tracker.hpp class_centroid), whichever tracker holds the window: the",
        "trackers then differ in where the window is and when it is valid (losses, precision, fix ratio, fps),",
        "and their centre errors on the frames they track mostly coincide.",
        "",
        "`prev` columns: the figures this report had before this regeneration (same scenario and tracker",
        "name; `-` where it had none): then every tracker ran at --window 16 and the OpenCV baselines",
        "reported every frame valid (no common validity test).",
        "",
        "Metric definitions (host_ref/eval/tracking_metrics.hpp): centre error against the rendered image",
        f"centroid on frames the tracker claims; precision@X = share of visible frames tracked within X px; loss =",
        f"a correct track (within {CORRECT_RADIUS_PX:.0f} px) becomes incorrect while the landmark stays visible;",
        "re-acquire = frames from a landmark becoming visible again (occluder gone) to the first correct track;",
        "id switch = a track sitting on another landmark.",
        "",
    ]

    # Acceptance (issue 4)
    def summ(s, t):
        return results[(s, t)][0]["summary"]

    checks = []
    if "fast_motion" in args.scenarios:
        fm = summ("fast_motion", "fmepf-100")
        mean = fm["center_err_px_mean"]
        checks.append(("fast_motion FMEPF-100: 0 losses, mean centre error <= 1.0 px",
                       f"{fm['losses']} losses, mean {fmt(mean)} px",
                       fm["losses"] == 0 and mean is not None and mean <= 1.0))
        if "pf-300" in args.trackers:
            pf = summ("fast_motion", "pf-300")
            checks.append(("fast_motion PF-300 (reported as measured)",
                           f"{pf['losses']} losses, mean {fmt(pf['center_err_px_mean'])} px, precision@5px "
                           f"{fmt(pf['precision_5px'], 3)}", None))
    if "occlusion_chaff" in args.scenarios:
        oc = summ("occlusion_chaff", "fmepf-100")
        checks.append(("occlusion_chaff FMEPF-100: every landmark re-acquired within 3 frames",
                       f"max {oc['reacquire_frames_max']} frames", oc["reacquire_frames_max"] <= 3))
    if "csrt" in args.trackers:
        for s in args.scenarios:
            f, c = summ(s, "fmepf-100"), summ(s, "csrt")
            ratio = f["fps"] / c["fps"] if c["fps"] else None
            ok = ratio is not None and ratio >= 10 and (f["precision_5px"] or 0) >= (c["precision_5px"] or 0)
            checks.append((f"{s}: FMEPF-100 >= 10x CSRT frames/s, precision@5px >= CSRT's",
                           f"{fmt(ratio, 1)}x ({fmt(f['fps'], 0)} vs {fmt(c['fps'], 0)} frames/s), precision@5px "
                           f"{fmt(f['precision_5px'], 3)} vs {fmt(c['precision_5px'], 3)}", ok))
    lines += ["## Acceptance (issue 4), measured", ""]
    lines += [table([[a, b, "as measured" if ok is None else ("PASS" if ok else "FAIL")] for a, b, ok in checks],
                    ["criterion", "measured", "verdict"]), ""]

    header = ["tracker", "centre err mean px", "prev", "p95 px", "prec@2px", "prec@5px", "prev", "losses",
              "re-acq max", "id sw.", "fps", "fix ratio"]
    for s in args.scenarios:
        rows = []
        for t in args.trackers:
            e, sm = results[(s, t)]
            x = e["summary"]
            prev_err, prev_prec = previous.get((s, t), ("-", "-"))
            rows.append([t, fmt(x["center_err_px_mean"]), prev_err, fmt(x["center_err_px_p95"]),
                         fmt(x["precision_2px"], 3), fmt(x["precision_5px"], 3), prev_prec, str(x["losses"]), str(x["reacquire_frames_max"]),
                         str(x["id_switches"]), fmt(x["fps"], 0), fmt(e["pose"]["fix_ratio"], 3)])
        frames = results[(s, args.trackers[0])][1]["frames"]
        lines += [f"## {s} ({frames} frames)", "", table(rows, header), ""]

    if args.real_footage:
        with open(args.real_footage) as f:
            lines += [f.read(), ""]
    styles = [("fmepf-100", "b.-"), ("fmepf-100-w16", "C0x-"), ("fmepf-50", "c.-"), ("pf-100", "m.-"), ("pf-300", "r.-"), ("csrt", "g.-"),
              ("kcf", "y.-"), ("mosse", "k.:"), ("camshift", "o-")]
    styles = [(n, st if st != "o-" else "C1.-") for n, st in styles if n in args.trackers]
    if "fast_motion" in args.scenarios:
        plot_trajectories(args.work, "fast_motion", [p for p in styles if p[0] in ("fmepf-100", "pf-300", "csrt")],
                          os.path.join(out_dir, "tracking_trajectories.png"))
        lines += ["## Estimated vs true image trajectories (as Fig. 12), fast_motion", "",
                  "![trajectories](tracking_trajectories.png)", ""]
    err_scenarios = [s for s in ("fast_motion", "occlusion_chaff", "distractors", "pal_drive", "size_sweep")
                     if s in args.scenarios]
    if err_scenarios:
        plot_center_error(args.work, err_scenarios, styles, os.path.join(out_dir, "tracking_center_error.png"))
        lines += ["## Centre error over frames", "", "![centre error](tracking_center_error.png)", ""]
    with open(args.out, "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
