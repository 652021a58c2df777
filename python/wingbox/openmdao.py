"""``wingbox.openmdao.WingboxComp``: wingbox as an OpenMDAO ``ExplicitComponent`` for MDO
loops (needs ``pip install openmdao``; the rest of the package does not).

Inputs are chosen numeric catalogue parameters (spar positions, rib pitch, stringer pitch,
MTOW, mass factors …; materials are chosen outside the loop, a material index has no
derivative), in their SI unit. Outputs:

======================  ======  ==============================================================
``box_mass``            kg      wing box of both wings (JSON ``mass.wing``)
``factored_box_mass``   kg      with the ``mass_factor_*`` of each component (``factored_wing``)
``margins``             \\-      smallest margin of safety of each component over the span, in
                                the order of :data:`COMPONENTS` (upper skin, lower skin, front
                                web, rear web, rib)
``ms_min``              \\-      the smallest of them
``tip_deflection``      m       limit-load tip deflection of each static case (1 g MTOW, the
                                critical up-bending case: :attr:`WingboxComp.static_cases`)
``tip_twist``           rad     their tip twist
``f_bending``           Hz      first bending frequency of each mass case
``f_torsion``           Hz      first torsion frequency of each mass case
======================  ======  ==============================================================

Partial derivatives are finite differences (``declare_partials(method="fd")``), except those
of ``factored_box_mass`` with respect to the mass factors, which are analytic when the loads ↔
mass iteration is off: factored wing = 2 ∫ [f_covers (skins + stringers) + f_webs webs + f_ribs
ribs] dy (docs/method.md §8), so ∂/∂f_covers = 2 (upper + lower cover), ∂/∂f_webs = 2 webs,
∂/∂f_ribs = 2 ribs, and nothing else depends on them.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import openmdao.api as om

import wingbox

#: The components, in the order of the ``margins`` output.
COMPONENTS: Tuple[str, ...] = ("t_skin_upper", "t_skin_lower", "t_web_front", "t_web_rear", "t_rib")

#: The mass factors, the cover/web/rib masses (half wing) their analytic partials use.
MASS_FACTORS: Dict[str, Tuple[str, ...]] = {
    "mass_factor_covers": ("upper_cover", "lower_cover"),
    "mass_factor_webs": ("webs",),
    "mass_factor_ribs": ("ribs",),
}

_UNITS = {"-": None, "m2": "m**2", "m3": "m**3", "kg/m3": "kg/m**3", "N m": "N*m", "m/s2": "m/s**2"}


def openmdao_units(si_symbol: Optional[str]) -> Optional[str]:
    """The OpenMDAO unit string of a catalogue SI unit (``"m2"`` → ``"m**2"``, ``"-"`` →
    None)."""
    if si_symbol is None:
        return None
    return _UNITS.get(si_symbol, si_symbol)


class WingboxComp(om.ExplicitComponent):
    """The wing box of an aircraft sized by wingbox (method standard) as an OpenMDAO
    component; see the module for its inputs and outputs.

    Options: ``aircraft`` (a :class:`wingbox.Aircraft`, copied, or the path of an input),
    ``parameters`` (the catalogue names that become inputs), ``cases`` and ``iterate`` (as in
    :func:`wingbox.size`), ``fd_step`` and ``fd_form`` (the finite differences: a step relative
    to each input's value, default 1e-5, and the form, default central: the outputs carry noise
    of about 1e-12 relative, so steps below about 1e-6 difference that noise).

    A point where the reader refuses the values (e.g. a rear spar ahead of the front spar)
    raises ``om.AnalysisError``, so that a driver can step back.
    """

    def initialize(self) -> None:
        self.options.declare("aircraft", desc="a wingbox.Aircraft or the path of an input")
        self.options.declare(
            "parameters",
            default=("front_spar", "rear_spar", "rib_pitch"),
            types=(list, tuple),
            desc="numeric catalogue parameters that become inputs (SI units)",
        )
        self.options.declare("cases", default=None, allow_none=True, desc="generated, explicit or both")
        self.options.declare("iterate", default=False, types=bool, desc="loads ↔ mass iteration")
        # the outputs carry noise of about 1e-12 relative (the sized margins are ~1e-12, not 0):
        # steps below about 1e-6 difference that noise
        self.options.declare("fd_step", default=1e-5, types=float, desc="relative finite-difference step")
        self.options.declare("fd_form", default="central", values=("forward", "central", "backward"))

    def setup(self) -> None:
        src = self.options["aircraft"]
        self._aircraft = src.copy() if isinstance(src, wingbox.Aircraft) else wingbox.read(src)
        self._cache: List[Tuple[Tuple[float, ...], wingbox.Result]] = []
        names = [self._aircraft.describe(p)["name"] for p in self.options["parameters"]]
        self._names = names
        start: List[float] = []
        for name in names:
            info = self._aircraft.describe(name)
            if info["kind"] != "number":
                raise ValueError(
                    f"WingboxComp input '{name}' is a {info['kind']}: inputs are numeric parameters "
                    "(choose materials outside the loop)"
                )
            value = self._aircraft[name]
            if not isinstance(value, float):
                raise ValueError(f"WingboxComp input '{name}' has no value in the input: set it on the aircraft first")
            start.append(value)
            self.add_input(name, val=value, units=openmdao_units(info["unit"]), desc=info["meaning"])
        first = self._size(tuple(start))
        self.static_cases: List[str] = list(first.static_cases["label"])
        self.mass_cases: List[str] = list(first.frequencies["mass_case"])
        self.add_output("box_mass", val=0.0, units="kg", desc="wing box of both wings")
        self.add_output("factored_box_mass", val=0.0, units="kg", desc="with the mass factors")
        self.add_output("margins", val=np.zeros(len(COMPONENTS)), desc="smallest MS of each component")
        self.add_output("ms_min", val=0.0, desc="smallest MS of the box")
        self.add_output("tip_deflection", val=np.zeros(len(self.static_cases)), units="m")
        self.add_output("tip_twist", val=np.zeros(len(self.static_cases)), units="rad")
        self.add_output("f_bending", val=np.zeros(len(self.mass_cases)), units="Hz")
        self.add_output("f_torsion", val=np.zeros(len(self.mass_cases)), units="Hz")

    def setup_partials(self) -> None:
        analytic = [n for n in self._names if n in MASS_FACTORS and not self.options["iterate"]]
        fd = [n for n in self._names if n not in analytic]
        step, form = self.options["fd_step"], self.options["fd_form"]
        if fd:
            self.declare_partials("*", fd, method="fd", step=step, form=form, step_calc="rel")
        for name in analytic:
            self.declare_partials("factored_box_mass", name)

    def _size(self, point: Tuple[float, ...]) -> wingbox.Result:
        """The result at `point` (the inputs' values), from the last few points computed."""
        for p, r in self._cache:
            if p == point:
                return r
        try:
            self._aircraft.update(dict(zip(self._names, point)))
            r = wingbox.size(self._aircraft, cases=self.options["cases"], iterate=self.options["iterate"])
        except wingbox.Error as e:
            raise om.AnalysisError(f"wingbox: {e}") from e
        self._cache = (self._cache + [(point, r)])[-4:]
        return r

    def _point(self, inputs: Any) -> Tuple[float, ...]:
        return tuple(float(inputs[n][0]) for n in self._names)

    def compute(self, inputs: Any, outputs: Any) -> None:
        r = self._size(self._point(inputs))
        outputs["box_mass"] = r.mass["wing"]
        outputs["factored_box_mass"] = r.mass["factored_wing"]
        margins = np.array([np.nanmin(r.margins[c]["min"]) for c in COMPONENTS])
        outputs["margins"] = margins
        outputs["ms_min"] = margins.min()
        outputs["tip_deflection"] = r.static_cases["tip_deflection"]
        outputs["tip_twist"] = r.static_cases["tip_twist"]
        outputs["f_bending"] = r.frequencies["bending"]
        outputs["f_torsion"] = r.frequencies["torsion"]

    def compute_partials(self, inputs: Any, partials: Any) -> None:
        if self.options["iterate"]:
            return
        names = [n for n in self._names if n in MASS_FACTORS]
        if not names:
            return
        m = self._size(self._point(inputs)).mass
        for name in names:
            partials["factored_box_mass", name] = 2.0 * sum(m[k] for k in MASS_FACTORS[name])
