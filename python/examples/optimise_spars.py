"""Minimum box mass of the MALE UAV over the spar positions and the rib pitch, every margin
≥ 0, with OpenMDAO's ScipyOptimizeDriver (SLSQP) and wingbox.openmdao.WingboxComp.

The sizing makes every margin of the sized box ≥ 0 by construction (each thickness is sized
to its criteria), so the margin constraint guards the result rather than shaping it: alone it
would let the optimiser narrow the box to its bounds (the covers are strength-sized, their mass
follows the depth, deepest near 0.3 c). The first torsion frequency at MTOW is kept no lower
than the baseline design's (47.8 Hz; torsional stiffness is what a narrower box loses), which
gives an interior optimum of the spar positions. Result and discussion: docs/python.md.

    python python/examples/optimise_spars.py          # from the repository root
"""

from __future__ import annotations

import os
import tempfile

import openmdao.api as om

from wingbox.openmdao import COMPONENTS, WingboxComp

INPUT = "aircraft/male-uav.xlsx"
BOUNDS = {"front_spar": (0.10, 0.30), "rear_spar": (0.50, 0.75), "rib_pitch": (0.20, 0.80)}
F_TORSION_MIN_HZ = 47.8


def optimise() -> dict:
    """Run the optimisation; returns the start and optimum values and the driver's outcome.
    OpenMDAO writes its files under $OPENMDAO_WORKDIR (the working directory by default)."""
    prob = om.Problem(reports=False)
    comp = WingboxComp(aircraft=INPUT, parameters=list(BOUNDS))  # central differences, relative step 1e-5
    prob.model.add_subsystem("wing", comp, promotes=["*"])
    prob.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-9, maxiter=100, disp=False)
    for name, (lo, hi) in BOUNDS.items():
        prob.model.add_design_var(name, lower=lo, upper=hi)
    prob.model.add_objective("box_mass", ref=100.0)
    prob.model.add_constraint("margins", lower=0.0)
    prob.model.add_constraint("f_torsion", lower=F_TORSION_MIN_HZ, indices=[0], ref=10.0)
    prob.setup()
    prob.run_model()
    keys = [*BOUNDS, "box_mass", "ms_min", "f_torsion", "f_bending", "tip_deflection"]
    start = {k: prob.get_val(k).copy() for k in keys}
    outcome = prob.run_driver()
    best = {k: prob.get_val(k).copy() for k in keys}
    margins = dict(zip(COMPONENTS, prob.get_val("margins")))
    return {"start": start, "optimum": best, "success": bool(outcome.success), "iterations": prob.driver.iter_count, "margins": margins}


def main() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        os.environ.setdefault("OPENMDAO_WORKDIR", tmp)
        r = optimise()
    print(f"converged: {r['success']} after {r['iterations']} driver iterations")
    for label in ("start", "optimum"):
        v = r[label]
        print(
            f"{label:8s} front_spar {v['front_spar'][0]:.4f}  rear_spar {v['rear_spar'][0]:.4f}  "
            f"rib_pitch {v['rib_pitch'][0]:.4f} m  box mass {v['box_mass'][0]:.2f} kg  "
            f"ms_min {v['ms_min'][0]:.2e}  f_torsion(MTOW) {v['f_torsion'][0]:.3f} Hz  "
            f"f_bending(MTOW) {v['f_bending'][0]:.3f} Hz  tip deflection (critical) {v['tip_deflection'][1]:.3f} m"
        )


if __name__ == "__main__":
    main()
