#!/usr/bin/env python3
"""Write aircraft/baruna-swept/: Baruna-1 (aircraft/baruna) with its leading edge swept 25 deg
outboard of a side of body at 2.48 m (issue: box mechanics, the swept variant). Everything else
is Baruna's: planform chords, lift shape, masses, fuel, engines (moved aft with the leading edge
at their span), materials. The thesis sheets (Legacy*) and the as-designed thicknesses are left
out: they describe the unswept wing.

    python3 scripts/swept_baruna.py        # from the repository root
"""
import csv, math, pathlib, shutil

SRC, DST = pathlib.Path("aircraft/baruna"), pathlib.Path("aircraft/baruna-swept")
Y_SOB, SWEEP_DEG = 2.48, 25.0
TAN = math.tan(math.radians(SWEEP_DEG))


def x_shift(y):
    """Leading-edge x added at span y [m]."""
    return max(0.0, y - Y_SOB) * TAN


def main():
    if DST.exists():
        shutil.rmtree(DST)
    DST.mkdir()
    for f in SRC.glob("*.csv"):
        if f.name.startswith("Legacy") or f.name == "Sources.csv":
            continue
        rows = list(csv.reader(f.open(newline="")))
        if f.name == "Stations.csv":
            head = rows[0]
            keep = [i for i, h in enumerate(head) if not h.startswith(("t_skin", "t_web", "t_rib"))]
            iy, ix = head.index("y [m]"), head.index("x_le [m]")
            out = [[head[i] for i in keep]]
            for r in rows[1:]:
                r[ix] = f"{float(r[ix]) + x_shift(float(r[iy])):.9f}"
                out.append([r[i] for i in keep])
            rows = out
        elif f.name == "PointMasses.csv":
            head = [h.split(" ")[0] for h in rows[0]]
            iy, ix = head.index("y"), head.index("x")
            for r in rows[1:]:
                if r and r[0] and not r[0].startswith("#"):
                    r[ix] = f"{float(r[ix]) + x_shift(float(r[iy])):.6f}"
        elif f.name == "Aircraft.csv":
            rows = [r for r in rows if r[0] not in ("side_of_body", "name")]
            rows.insert(1, ["name", "Baruna-1 swept", "", f"Baruna-1 with its leading edge swept {SWEEP_DEG:g} deg outboard of the side of body (scripts/swept_baruna.py)"])
            rows.append(["side_of_body", f"{Y_SOB}", "m", "side of body of the swept variant (issue: box mechanics)"])
        with (DST / f.name).open("w", newline="") as o:
            csv.writer(o, lineterminator="\n").writerows(rows)
    (DST / "Sources.csv").write_text(
        "item,source\nall,aircraft/baruna (see its Sources.csv); leading edge swept "
        f"{SWEEP_DEG:g} deg outboard of y = {Y_SOB} m by scripts/swept_baruna.py\n"
    )


if __name__ == "__main__":
    main()
