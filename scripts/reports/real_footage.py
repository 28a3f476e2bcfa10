"""Real footage (issue 13): every tracker through `omninav track` on the videos Debian's opencv-doc ships,
scored against truth annotated by hand (tests/host_ref/real_footage/*.csv; how each was made is in its
header). Writes a Markdown section that tracking_report.py puts into reports/tracking.md.

  real_footage.py --omninav BIN --work DIR --out SECTION.md

Truth files: `frame,cx,cy,state` key rows; between two `visible` rows the point is interpolated
linearly, an `absent` row makes every frame up to the next row absent (a last one: to the end of the
video), frames before the first row are not scored. `omninav track` writes x,y as the box's top-left pixel: its centre is x + (w - 1) / 2.
"""
import argparse
import csv
import json
import os
import subprocess

VIDEO_DIR = "/usr/share/doc/opencv-doc/examples/data"  # Debian 12's opencv-doc (./dev setup)
TRUTH_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "host_ref", "real_footage")

# name, video, truth file, start frame, init box x,y,w,h (centred on the truth point at the start frame)
CLIPS = [
    ("vtest: red jacket", "vtest.avi", "vtest_red_jacket.csv", 430, "689,287,30,36"),
    ("Megamind: purple dress", "Megamind.avi", "megamind_dress.csv", 4, "242,427,120,100"),
    ("Megamind: blue sweater", "Megamind.avi", "megamind_sweater.csv", 98, "446,362,100,100"),
    ("Megamind_bugy: purple dress", "Megamind_bugy.avi", "megamind_dress.csv", 4, "242,427,120,100"),
    ("Megamind_bugy: blue sweater", "Megamind_bugy.avi", "megamind_sweater.csv", 98, "446,362,100,100"),
]
TRACKERS = ["fmepf", "pf", "csrt", "kcf", "mosse", "camshift"]


def load_truth(path):
    """frame -> (cx, cy), or None while the target is gone; frames the file does not reach are absent
    from the map (not scored), except after a last `absent` row, which holds to the end."""
    with open(path) as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    keys = [(int(r["frame"]), r["state"], r["cx"], r["cy"]) for r in rows]
    truth = TruthTrack(keys[-1][0] if keys[-1][1] == "absent" else None)
    for (f0, s0, x0, y0), nxt in zip(keys, keys[1:] + [None]):
        if s0 != "visible":
            truth.update({f: None for f in range(f0, nxt[0] if nxt else f0 + 1)})
            continue
        x0, y0 = float(x0), float(y0)
        truth[f0] = (x0, y0)
        if nxt and nxt[1] == "visible":
            f1, x1, y1 = nxt[0], float(nxt[2]), float(nxt[3])
            for f in range(f0 + 1, f1):
                a = (f - f0) / (f1 - f0)
                truth[f] = (x0 + a * (x1 - x0), y0 + a * (y1 - y0))
    return truth


class TruthTrack(dict):
    """The interpolated truth; `absent_from`: frames from there on are gone (a last `absent` row)."""

    def __init__(self, absent_from):
        super().__init__()
        self.absent_from = absent_from

    def state(self, frame):
        """'gone', 'unknown' or (cx, cy)."""
        if frame in self:
            return self[frame] or "gone"
        return "gone" if self.absent_from is not None and frame >= self.absent_from else "unknown"


def score(track_csv, summary_json, truth, init_box):
    """The table's figures for one run; frames after the init frame only."""
    w0, h0 = (float(v) for v in init_box.split(",")[2:])
    radius = max(w0, h0) / 2  # "on the target": centre within half the initial box
    with open(track_csv) as f:
        rows = [r for r in csv.DictReader(f) if r["status"] != "init"]
    m = {"visible": 0, "absent": 0, "ok_visible": 0, "on_target": 0, "lost_visible": 0, "ok_absent": 0,
         "err_ok": [], "err_all": []}
    for r in rows:
        t = truth.state(int(r["frame"]))
        ok = r["status"] == "ok"
        if t == "unknown":
            continue
        if t == "gone":
            m["absent"] += 1
            m["ok_absent"] += ok
            continue
        cx = float(r["x"]) + (float(r["w"]) - 1) / 2
        cy = float(r["y"]) + (float(r["h"]) - 1) / 2
        err = ((cx - t[0]) ** 2 + (cy - t[1]) ** 2) ** 0.5
        m["visible"] += 1
        m["err_all"].append(err)
        if ok:
            m["ok_visible"] += 1
            m["err_ok"].append(err)
            m["on_target"] += err <= radius
        else:
            m["lost_visible"] += 1
    mean = lambda v: sum(v) / len(v) if v else None  # noqa: E731
    m["mean_err_ok"], m["mean_err_all"] = mean(m.pop("err_ok")), mean(m.pop("err_all"))
    with open(summary_json) as f:
        summary = json.load(f)
    m["fps"], m["target_only_share"] = summary["fps"], summary["target_only_share"]
    m["radius"] = radius
    return m


def fmt(v, digits=1):
    return "-" if v is None else f"{v:.{digits}f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--omninav", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    results = []
    for name, video, truth_file, start, init in CLIPS:
        truth = load_truth(os.path.join(TRUTH_DIR, truth_file))
        for tracker in TRACKERS:
            run = os.path.join(args.work, "real_footage", video.split(".")[0] + "_" + truth_file.split(".")[0], tracker)
            subprocess.run([args.omninav, "track", "--input", os.path.join(VIDEO_DIR, video), "--init", init,
                            "--start-frame", str(start), "--tracker", tracker, "--seed", "1", "--out", run, "--force"],
                           check=True, stdout=subprocess.DEVNULL)
            results.append((name, video, start, init, tracker,
                            score(os.path.join(run, "track.csv"), os.path.join(run, "summary.json"), truth, init)))
    with open(os.path.join(args.work, "real_footage.json"), "w") as f:
        json.dump([{"clip": r[0], "tracker": r[4], **r[5]} for r in results], f, indent=1)

    lines = ["## Real footage: the videos Debian's opencv-doc ships", "",
             "`omninav track --input VIDEO --init x,y,w,h --start-frame N --tracker T` (default options) on",
             f"`{VIDEO_DIR}/`, every tracker wrapped in the same validity test as in the navigator",
             "(algo/tracking/validated_tracker.hpp: colour score against the model learned from the --init box,",
             "box kept in the frame, the tracker's own \"lost\" kept). Truth: a point on the target annotated by",
             "hand on key frames and interpolated linearly (tests/host_ref/real_footage/*.csv: which point, how it",
             "was read, reading error +-3 px on vtest, +-5 px on Megamind); it says where the target is in view",
             "and where it is gone (out of the frame, or a shot cut). The init box is centred on the truth point.",
             "Columns: frames after the init frame with the target in view / gone; `ok` = frames the tracker",
             "reports valid; `on target` = ok frames within half the init box of the truth; mean error over the",
             "ok frames in view, and over every in-view frame with the box as reported (ok or not); `lost in",
             "view`; `ok while gone` = frames claimed on a target that is not there (a wrong target); frames/s",
             "of the tracker's CPU time.", "",
             "Which targets have a distinct colour: `target-only share` (summary.json) is the init box's mean",
             "foreground weight per pixel, how much of its colour its surround lacks. vtest's red jacket has",
             "one. Megamind's dress and sweater look purple and blue to the eye, but under the film's dim",
             "warm light their chroma sits in the near-neutral UV bins (16 x 16) their surroundings fill",
             "too (share 0): no colour score can tell them from skin or the dark background, so they are",
             "listed to show that limit (a box reported `ok` on a wrong target), not as colour targets. Megamind_bugy is Megamind with single",
             "corrupted frames (40, 75, 95, 100, 115: bands of flat colour, shifted rows) and is scored",
             "against Megamind's truth; tree.avi is left out (OpenCV decodes 68 of its 444 frames and nothing",
             "in them has a colour apart from the washed-out sky and leaves).", ""]
    header = ["tracker", "in view / gone", "ok", "on target", "mean err ok px", "mean err all px", "lost in view",
              "ok while gone", "frames/s"]
    for name, video, start, init, _tracker, _m in results[::len(TRACKERS)]:
        rows = []
        for r in results:
            if r[0] != name:
                continue
            m = r[5]
            rows.append([r[4], f"{m['visible']} / {m['absent']}", str(m["ok_visible"]), str(m["on_target"]),
                         fmt(m["mean_err_ok"]), fmt(m["mean_err_all"]), str(m["lost_visible"]), str(m["ok_absent"]),
                         fmt(m["fps"], 0)])
        share = next(r[5]["target_only_share"] for r in results if r[0] == name)
        lines += [f"### {name} (`{video}`, --start-frame {start}, --init {init}, target-only share {share:.2f})", "",
                  "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        lines += ["| " + " | ".join(row) + " |" for row in rows] + [""]
    with open(args.out, "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
