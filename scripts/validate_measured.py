#!/usr/bin/env python3
"""Models against measured skies: luminance and chromaticity errors per scan, ring and distance from the sun.

    python3 scripts/validate_measured.py OUT_DIR [SCAN.csv ...] [--models LIST]
            [--turbidity T[,T...] | --atmosphere FILE.yaml [--atmosphere ...]]
            [--altitude-m 0] [--sun-exclude-deg 10] [--skyrender build/skyrender] [--lut FILE]

For each measured sky file (default: the four scans of data/measured-sky/; the format is the
measured sky file of docs/spec/cli.md, `fit-atmosphere`), each model (default: reference, thesis,
preetham, hoffman-preetham, nielsen, hosek-wilkie, cie-clear, cie-overcast) and each atmosphere
(a turbidity, or a `--atmosphere` file passed through to `skyrender sky`), runs

    skyrender sky --model M --altitude-m H --sun-zenith-deg S --directions SCAN.csv --out X.csv
                  (--turbidity T | --atmosphere A.yaml)

on the scan's own directions and compares the model's luminance Y (and chromaticity x, y) with the
measured ones. A model that `skyrender` refuses for the case (a ground-level model above its
altitude, a name this build does not know, ...) is skipped, with the reason printed.

Samples used: the rows without a flag, farther than --sun-exclude-deg from the sun (the
instrument's field of view and the aureole spoil the nearest). Figures, with e = Y_model / Y_measured - 1:
  * abs RMS: sqrt(mean(e^2));
  * shape RMS: the same after scaling the model to the measurement's mean over the used samples
    (Y_model * mean(Y_measured) / mean(Y_model)): the shape of the sky alone, free of calibration
    and of the aerosol amount's overall brightness; `scale` is that factor;
  * median e (signed), zenith ratio Y_model / Y_measured at the zenith;
  * |dxy| median: the median of hypot(x_model - x_measured, y_model - y_measured);
each for the whole scan, per ring (view zenith) and per distance from the sun (bins 10-20,
20-40, 40-70, 70-110, 110-180 deg; with --sun-exclude-deg below 10 the samples closer than 10 deg
count in the whole-scan figures only), and pooled over every scan (each scan scaled by its own
factor for the shape figures).

Writes OUT_DIR/figures.csv (one row per scan or `all`, model, atmosphere, group and bin),
OUT_DIR/samples.csv (every used and left-out sample with both luminances), OUT_DIR/sky/ (the
`skyrender sky` outputs) and OUT_DIR/plots/<scan>_<atmosphere>.png (measured and modelled
luminance against azimuth, one panel a ring), and prints the markdown tables for
docs/validation.md on stdout (progress and skips go to stderr).

Observer altitude: 0 (the default): the models' ground is the site's ground, so the aerosol
column above the observer is the model's whole column, as a sun photometer at the site measures
it (the site is about 250 m above sea level; --altitude-m 250 puts the observer above 19 % of the
reference aerosol instead; docs/validation.md).
matplotlib and numpy are installed with pip (scripts/requirements.txt) when missing.
"""
import argparse
import csv
import glob
import importlib
import math
import os
import subprocess
import sys

from plot_style import MODEL_STYLE, OTHER_STYLE, ensure_packages

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
MODELS = ["reference", "thesis", "preetham", "hoffman-preetham", "nielsen", "hosek-wilkie", "cie-clear", "cie-overcast"]
SUN_BINS_DEG = [(10, 20), (20, 40), (40, 70), (70, 110), (110, 180)]

def fail(message):
    sys.exit(f"validate_measured: {message}")


# --- Reading ------------------------------------------------------------------------------------

def read_measured(path):
    """The measured sky file (docs/spec/cli.md): sun zenith, header, rows (dicts with line numbers)."""
    try:
        with open(path, newline="") as f:
            lines = f.read().splitlines()
    except OSError as e:
        fail(f"{path}: cannot read ({e.strerror})")
    sun_zenith = None
    header = None
    rows = []
    for n, line in enumerate(lines, 1):
        if line.startswith("#"):
            for word in line[1:].replace(",", " ").split():
                if word.startswith("sun_zenith_deg="):
                    try:
                        sun_zenith = float(word.split("=", 1)[1])
                    except ValueError:
                        fail(f"{path}:{n}: sun_zenith_deg: expected a number, found '{word}'")
            continue
        if not line.strip():
            continue
        fields = [c.strip() for c in line.split(",")]
        if header is None:
            header = fields
            for need in ("view_zenith_deg", "view_azimuth_deg", "Y"):
                if need not in header:
                    fail(f"{path}:{n}: the header has no column '{need}'")
            continue
        if len(fields) != len(header):
            fail(f"{path}:{n}: expected {len(header)} fields as in the header, found {len(fields)}")
        row = dict(zip(header, fields))
        row["_line"] = n
        rows.append(row)
    if header is None or sun_zenith is None:
        fail(f"{path}: no header line or no 'sun_zenith_deg=NUMBER' in the header comments")
    samples = []
    for r in rows:
        flag = r.get("flags", "")
        try:
            s = {
                "line": r["_line"],
                "flag": flag,
                "view_zenith_deg": float(r["view_zenith_deg"]),
                "view_azimuth_deg": float(r["view_azimuth_deg"]),
                "Y": float(r["Y"]) if not flag else math.nan,
                "x": float(r["x"]) if "x" in r and not flag else math.nan,
                "y": float(r["y"]) if "y" in r and not flag else math.nan,
            }
        except ValueError as e:
            fail(f"{path}:{r['_line']}: {e}")
        s["sun_distance_deg"] = sun_distance_deg(s["view_zenith_deg"], s["view_azimuth_deg"], sun_zenith)
        samples.append(s)
    if not samples:
        fail(f"{path}: no rows")
    # `skyrender sky --directions` reads a CSV whose header starts with these two columns and takes
    # the first two fields of each row: a measured file in that layout is a directions file as is.
    direct = header[:2] == ["view_zenith_deg", "view_azimuth_deg"]
    return {"path": path, "name": os.path.splitext(os.path.basename(path))[0], "sun_zenith_deg": sun_zenith,
            "samples": samples, "directions_as_is": direct}


def sun_distance_deg(zenith_deg, azimuth_deg, sun_zenith_deg):
    z, a, s = (math.radians(v) for v in (zenith_deg, azimuth_deg, sun_zenith_deg))
    c = math.cos(z) * math.cos(s) + math.sin(z) * math.sin(s) * math.cos(a)
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def read_sky_output(path):
    """Rows of a `skyrender sky` output: (zenith, azimuth, X, Y, Z)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return [(float(r["view_zenith_deg"]), float(r["view_azimuth_deg"]), float(r["X"]), float(r["Y"]), float(r["Z"])) for r in rows]


# --- Running the models -------------------------------------------------------------------------

def run_model(args, scan, model, atmosphere, out_dir):
    """Runs `skyrender sky` for one case: (rows, None) or (None, reason)."""
    sky_dir = os.path.join(out_dir, "sky")
    os.makedirs(sky_dir, exist_ok=True)
    out = os.path.join(sky_dir, f"{scan['name']}_{model}_{atmosphere['label']}.csv")
    directions = scan["path"]
    if not scan["directions_as_is"]:
        directions = os.path.join(sky_dir, f"{scan['name']}_directions.csv")
        with open(directions, "w") as f:
            f.write("view_zenith_deg,view_azimuth_deg\n")
            for s in scan["samples"]:
                f.write(f"{s['view_zenith_deg']!r},{s['view_azimuth_deg']!r}\n")
    cmd = [args.skyrender, "sky", "--model", model, "--altitude-m", repr(args.altitude_m),
           "--sun-zenith-deg", repr(scan["sun_zenith_deg"]), "--directions", directions, "--out", out] + atmosphere["args"]
    if args.lut and model == "thesis":
        cmd += ["--lut", args.lut]
    print("validate_measured: " + " ".join(cmd), file=sys.stderr)
    try:
        p = subprocess.run(cmd, capture_output=True, text=True)
    except OSError as e:
        fail(f"{args.skyrender}: cannot run ({e.strerror}); build it with scripts/build.sh")
    if p.returncode != 0:
        # skyrender's one-line message (CLI11 follows a usage error with a hint line).
        lines = [x for x in p.stderr.splitlines() if x.strip() and x != "Run with --help for more information."]
        reason = lines[0] if lines else "no message"
        return None, f"exit {p.returncode}: {reason}"
    rows = read_sky_output(out)
    if len(rows) != len(scan["samples"]):
        fail(f"{out}: {len(rows)} rows for the {len(scan['samples'])} directions of {scan['path']}")
    for r, s in zip(rows, scan["samples"]):
        if abs(r[0] - s["view_zenith_deg"]) > 1e-6 or abs(r[1] - s["view_azimuth_deg"]) > 1e-6:
            fail(f"{out}: direction ({r[0]}, {r[1]}) where {scan['path']}:{s['line']} has "
                 f"({s['view_zenith_deg']}, {s['view_azimuth_deg']})")
    return rows, None


# --- Figures ------------------------------------------------------------------------------------

def figures(pairs):
    """Figures of a group of used samples. pairs: list of (sample, X, Y, Z, scale) with scale the
    shape factor of the sample's scan."""
    import numpy as np

    if not pairs:
        return None
    ym = np.array([p[0]["Y"] for p in pairs])
    yp = np.array([p[2] for p in pairs])
    k = np.array([p[4] for p in pairs])
    e = yp / ym - 1.0
    es = k * yp / ym - 1.0
    dxy = []
    for s, X, Y, Z, _ in pairs:
        t = X + Y + Z
        if t > 0 and not math.isnan(s["x"]):
            dxy.append(math.hypot(X / t - s["x"], Y / t - s["y"]))
    return {
        "n": len(pairs),
        "rms_abs": float(np.sqrt(np.mean(e ** 2))),
        "rms_shape": float(np.sqrt(np.mean(es ** 2))),
        "median_rel_abs": float(np.median(e)),
        "median_rel_shape": float(np.median(es)),
        "dxy_median": float(np.median(dxy)) if dxy else math.nan,
    }


def used(sample, exclude_deg):
    return not sample["flag"] and sample["sun_distance_deg"] >= exclude_deg


def ring_key(sample):
    return round(sample["view_zenith_deg"], 2)


def bin_label(lo, hi):
    return f"{lo:g}-{hi:g}"


def sun_bin_of(sample):
    """The distance-from-the-sun bin of a sample ("10-20", ...), None below the first."""
    d = sample["sun_distance_deg"]
    for lo, hi in SUN_BINS_DEG:
        if lo <= d < hi or (hi == SUN_BINS_DEG[-1][1] and d == hi):
            return bin_label(lo, hi)
    return None


def group_figures(pairs_by_scan):
    """Figures of one model and atmosphere: {(scan, group, bin): figures}, scan 'all' pooled."""
    out = {}
    pooled = []
    for scan_name, pairs in pairs_by_scan.items():
        pooled += pairs
        out.update(groups_of(scan_name, pairs))
    out.update(groups_of("all", pooled))
    return out


def groups_of(scan_name, pairs):
    out = {(scan_name, "all", ""): figures(pairs)}
    for ring in sorted({ring_key(p[0]) for p in pairs}):
        out[(scan_name, "ring", f"{ring:g}")] = figures([p for p in pairs if ring_key(p[0]) == ring])
    for lo, hi in SUN_BINS_DEG:
        sel = [p for p in pairs if sun_bin_of(p[0]) == bin_label(lo, hi)]
        if sel:
            out[(scan_name, "sun_distance", bin_label(lo, hi))] = figures(sel)
    return out


# --- Output -------------------------------------------------------------------------------------

def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return ""
    return f"{v:.{digits}g}"


def pct(v):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return ""
    return f"{100 * v:.1f}"


def write_csv(path, header, rows):
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    os.replace(tmp, path)


def plot_scan(scan, atmosphere, model_rows, exclude_deg, path, dpi):
    """Measured and modelled luminance against azimuth, one panel a ring (the zenith one point)."""
    import matplotlib.pyplot as plt

    rings = sorted({ring_key(s) for s in scan["samples"]})
    cols = 3
    nrows = math.ceil(len(rings) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.2 * cols, 3.2 * nrows), squeeze=False)
    for ax in axes.flat[len(rings):]:
        ax.set_visible(False)
    for ax, ring in zip(axes.flat, rings):
        idx = [i for i, s in enumerate(scan["samples"]) if ring_key(s) == ring]
        idx.sort(key=lambda i: scan["samples"][i]["view_azimuth_deg"] % 360)
        az = [scan["samples"][i]["view_azimuth_deg"] % 360 for i in idx]
        for model, rows in model_rows.items():
            colour, marker = MODEL_STYLE.get(model, OTHER_STYLE)
            truth = model == "reference"  # drawn above the others
            ax.plot(az, [rows[i][3] for i in idx], color=colour, marker=marker, ms=6 if truth else 4, lw=1.6 if truth else 1,
                    zorder=4 if truth else 2, label=model)
        ok = [i for i in idx if used(scan["samples"][i], exclude_deg)]
        left = [i for i in idx if not scan["samples"][i]["flag"] and i not in ok]
        ax.scatter([scan["samples"][i]["view_azimuth_deg"] % 360 for i in ok], [scan["samples"][i]["Y"] for i in ok],
                   s=30, facecolors="white", edgecolors="black", linewidths=1.5, zorder=5, label="measured")
        if left:
            ax.scatter([scan["samples"][i]["view_azimuth_deg"] % 360 for i in left], [scan["samples"][i]["Y"] for i in left],
                       s=30, marker="x", color="grey", zorder=5, label=f"measured, < {exclude_deg:g} deg from the sun")
        ax.set_yscale("log")
        ax.set_xlim(-10, 370)
        ax.set_xticks(range(0, 361, 90))
        ax.set_title("zenith" if ring == 0 else f"view zenith {ring:g} deg", fontsize=9)
        ax.set_xlabel("azimuth from the sun, deg", fontsize=8)
        ax.set_ylabel("Y, cd/m²", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, which="both", alpha=0.25)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    for ax in axes.flat[1:len(rings)]:
        for h, label in zip(*ax.get_legend_handles_labels()):
            if label not in labels:
                handles.append(h)
                labels.append(label)
    fig.legend(handles, labels, loc="lower right", fontsize=8, ncol=2, bbox_to_anchor=(0.98, 0.04))
    fig.suptitle(f"{scan['name']}: sun zenith {scan['sun_zenith_deg']:g} deg, {atmosphere['label']}", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.96))
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=dpi)
    plt.close(fig)
    os.replace(tmp, path)


def markdown(results, scans, models, atmospheres, skipped, args):
    out = []
    exclude = args.sun_exclude_deg
    out.append(f"Observer {args.altitude_m:g} m; directions within {exclude:g} deg of the sun and flagged rows left out. "
               "Relative luminance error e = Y_model / Y_measured - 1 in per cent; shape: the model scaled to the "
               "measurement's mean; scale = mean(Y_measured) / mean(Y_model); |dxy|: median chromaticity distance.")
    out.append("")
    out.append("| model | atmosphere | scan | n | abs RMS % | shape RMS % | median e % | scale | zenith model/measured | \\|dxy\\| median |")
    out.append("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for a in atmospheres:
        for m in models:
            res = results.get((m, a["label"]))
            if res is None:
                continue
            for scan_name in [s["name"] for s in scans] + ["all"]:
                f = res["figures"].get((scan_name, "all", ""))
                if f is None:
                    continue
                scale = res["scale"].get(scan_name)
                zr = res["zenith_ratio"].get(scan_name)
                out.append(f"| {m} | {a['label']} | {scan_name} | {f['n']} | {pct(f['rms_abs'])} | {pct(f['rms_shape'])} | "
                           f"{pct(f['median_rel_abs'])} | {fmt(scale)} | {fmt(zr)} | {fmt(f['dxy_median'], 2)} |")
    for group, title, bins in [("sun_distance", "By distance from the sun (deg), all scans pooled: abs RMS % / shape RMS % / median e %",
                                [bin_label(lo, hi) for lo, hi in SUN_BINS_DEG]),
                               ("ring", "By ring (view zenith, deg), all scans pooled: abs RMS % / shape RMS % / median e %",
                                sorted({f"{ring_key(s):g}" for sc in scans for s in sc["samples"]}, key=float))]:
        out.append("")
        out.append(title)
        out.append("")
        out.append("| model | atmosphere | " + " | ".join(bins) + " |")
        out.append("| --- | --- | " + " | ".join("---" for _ in bins) + " |")
        for a in atmospheres:
            for m in models:
                res = results.get((m, a["label"]))
                if res is None:
                    continue
                cells = []
                for b in bins:
                    f = res["figures"].get(("all", group, b))
                    cells.append(f"{pct(f['rms_abs'])} / {pct(f['rms_shape'])} / {pct(f['median_rel_abs'])} (n {f['n']})" if f else "")
                out.append(f"| {m} | {a['label']} | " + " | ".join(cells) + " |")
    if skipped:
        out.append("")
        out.append("Skipped (refused by `skyrender sky`):")
        out.append("")
        for (m, label, scan_name), why in skipped.items():
            out.append(f"- {m}, {label}, {scan_name}: {why}")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out_dir", help="folder for figures.csv, samples.csv, sky/ and plots/")
    ap.add_argument("scans", nargs="*", help="measured sky files (default: data/measured-sky/*.csv)")
    ap.add_argument("--models", default=",".join(MODELS), help="comma-separated model names")
    ap.add_argument("--turbidity", default=None, help="comma-separated turbidities, one comparison each (default 1.5)")
    ap.add_argument("--atmosphere", action="append", default=[], help="atmosphere file for `skyrender sky --atmosphere` (repeatable)")
    ap.add_argument("--altitude-m", type=float, default=0.0, help="observer altitude above the models' ground, m (default 0: the models' ground is the site's)")
    ap.add_argument("--sun-exclude-deg", type=float, default=10.0, help="leave out directions closer to the sun (default 10)")
    ap.add_argument("--skyrender", default=os.path.join(REPO, "build", "skyrender"), help="the executable (default build/skyrender)")
    ap.add_argument("--lut", default="", help="LUT file for thesis (default: skyrender's)")
    ap.add_argument("--dpi", type=int, default=90)
    args = ap.parse_intermixed_args()

    if args.atmosphere and args.turbidity:
        fail("--turbidity and --atmosphere: give one or the other")
    if not (0 <= args.sun_exclude_deg <= 180):
        fail(f"--sun-exclude-deg {args.sun_exclude_deg:g}: expected 0..180")
    atmospheres = []
    for path in args.atmosphere:
        atmospheres.append({"label": os.path.splitext(os.path.basename(path))[0], "args": ["--atmosphere", path]})
    if not atmospheres:
        for t in (args.turbidity or "1.5").split(","):
            try:
                float(t)
            except ValueError:
                fail(f"--turbidity {args.turbidity}: expected comma-separated numbers")
            atmospheres.append({"label": f"T{float(t):g}", "args": ["--turbidity", t]})
    models = [m for m in args.models.split(",") if m]
    paths = args.scans or sorted(glob.glob(os.path.join(REPO, "data", "measured-sky", "*.csv")))
    if not paths:
        fail("no measured sky files")

    ensure_packages("validate_measured")
    import matplotlib
    matplotlib.use("Agg")

    os.makedirs(os.path.join(args.out_dir, "plots"), exist_ok=True)
    scans = [read_measured(p) for p in paths]
    results, skipped = {}, {}
    sample_rows = []
    for a in atmospheres:
        plotted = {s["name"]: {} for s in scans}
        for m in models:
            pairs_by_scan, scale, zenith_ratio = {}, {}, {}
            for scan in scans:
                rows, why = run_model(args, scan, m, a, args.out_dir)
                if rows is None:
                    skipped[(m, a["label"], scan["name"])] = why
                    print(f"validate_measured: skipped {m}, {a['label']}, {scan['name']}: {why}", file=sys.stderr)
                    continue
                plotted[scan["name"]][m] = rows
                use = [(s, r[2], r[3], r[4]) for s, r in zip(scan["samples"], rows) if used(s, args.sun_exclude_deg)]
                if not use:
                    fail(f"{scan['path']}: no samples left after leaving out those within {args.sun_exclude_deg:g} deg of the sun")
                k = sum(p[0]["Y"] for p in use) / sum(p[2] for p in use)
                scale[scan["name"]] = k
                pairs_by_scan[scan["name"]] = [p + (k,) for p in use]
                for s, r in zip(scan["samples"], rows):
                    if used(s, args.sun_exclude_deg) and s["view_zenith_deg"] == 0:
                        zenith_ratio[scan["name"]] = r[3] / s["Y"]
                    t = r[2] + r[3] + r[4]
                    sample_rows.append([scan["name"], m, a["label"], s["line"], s["view_zenith_deg"], s["view_azimuth_deg"],
                                        f"{s['sun_distance_deg']:.3f}", "yes" if used(s, args.sun_exclude_deg) else "no", s["flag"],
                                        s["Y"], r[3], fmt(r[3] / s["Y"] - 1, 5) if not s["flag"] else "",
                                        fmt(k * r[3] / s["Y"] - 1, 5) if not s["flag"] else "",
                                        s["x"], s["y"], fmt(r[2] / t, 5) if t > 0 else "", fmt(r[3] / t, 5) if t > 0 else ""])
            if pairs_by_scan:
                results[(m, a["label"])] = {"figures": group_figures(pairs_by_scan), "scale": scale, "zenith_ratio": zenith_ratio}
        for scan in scans:
            if plotted[scan["name"]]:
                plot_scan(scan, a, plotted[scan["name"]], args.sun_exclude_deg,
                          os.path.join(args.out_dir, "plots", f"{scan['name']}_{a['label']}.png"), args.dpi)

    if not results:
        first = next(iter(skipped.values()), "no runs")
        fail(f"no model answered any scan; the first refusal: {first}")
    fig_rows = []
    for (m, label), res in results.items():
        for (scan_name, group, b), f in res["figures"].items():
            fig_rows.append([scan_name, m, label, group, b, f["n"], fmt(f["rms_abs"], 5), fmt(f["rms_shape"], 5),
                             fmt(f["median_rel_abs"], 5), fmt(f["median_rel_shape"], 5), fmt(f["dxy_median"], 5),
                             fmt(res["scale"].get(scan_name), 5) if group == "all" else "",
                             fmt(res["zenith_ratio"].get(scan_name), 5) if group == "all" else ""])
    write_csv(os.path.join(args.out_dir, "figures.csv"),
              ["scan", "model", "atmosphere", "group", "bin", "n", "rms_abs", "rms_shape", "median_rel_abs", "median_rel_shape",
               "dxy_median", "scale", "zenith_ratio"], fig_rows)
    write_csv(os.path.join(args.out_dir, "samples.csv"),
              ["scan", "model", "atmosphere", "line", "view_zenith_deg", "view_azimuth_deg", "sun_distance_deg", "used", "flags",
               "Y_measured", "Y_model", "rel_err", "rel_err_shape", "x_measured", "y_measured", "x_model", "y_model"], sample_rows)
    print(markdown(results, scans, models, atmospheres, skipped, args))
    print(f"validate_measured: {len(results)} model and atmosphere pairs, {len(skipped)} skipped runs; "
          f"{args.out_dir}/figures.csv, samples.csv, plots/", file=sys.stderr)


if __name__ == "__main__":
    main()
