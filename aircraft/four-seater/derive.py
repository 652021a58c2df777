#!/usr/bin/env python3
"""Derive the station table (Stations.csv) of the example four-seater (`wingbox init --example`).

An illustrative aircraft of the size of a four-seat Part 23 single-engine low-wing aeroplane
(such aeroplanes have b ~ 10.7 m, S ~ 15.8 m2, MTOW ~ 1 157 kg / 2 550 lb); it is no type's
data. Planform: constant chord 1.60 m to y = 2.40 m, straight taper to 1.10 m at the tip
(b/2 = 5.335 m); NACA 4-digit thickness form t/c = 0.15; unswept quarter chord is not
modelled: the leading edge is straight (x_le = 0).

Lift shape: Schrenk's approximation (NACA TM 948), c_s(y) = (c(y) + 4S/(pi b) sqrt(1 -
(2y/b)^2))/2, cl = c_s/c; only the shape matters (lift_scaling = trim). Wing mass per unit span
proportional to c^2 (box area), scaled so that the trapezoid integral is 60 kg per half wing
(ASSUMED, about 10 % of MTOW for both wings). Standard library only.
"""
import math, os

HERE = os.path.dirname(os.path.abspath(__file__))
S, B = 15.8, 10.67
SEMI = B / 2
Y_KINK, C_ROOT, C_TIP = 2.40, 1.60, 1.10
WING_HALF = 60.0
ys = [0.0, 0.8, 1.6, 2.4, 3.2, 4.0, 4.8, SEMI]


def chord(y):
    if y <= Y_KINK:
        return C_ROOT
    return C_ROOT + (C_TIP - C_ROOT) * (y - Y_KINK) / (SEMI - Y_KINK)


c = [chord(y) for y in ys]
ell = [4 * S / (math.pi * B) * math.sqrt(max(0.0, 1 - (2 * y / B) ** 2)) for y in ys]
cl = [0.5 * (ci + ei) / ci for ci, ei in zip(c, ell)]
raw = [ci * ci for ci in c]
integral = sum(0.5 * (raw[k] + raw[k + 1]) * (ys[k + 1] - ys[k]) for k in range(len(ys) - 1))
mass = [WING_HALF * r / integral for r in raw]
with open(os.path.join(HERE, "Stations.csv"), "w", newline="") as f:
    f.write("y [m],chord [m],cl [-],t_c [-],mass [kg/m]\n")
    for y, ci, cli, m in zip(ys, c, cl, mass):
        f.write(f"{y:.3f},{ci:.4f},{cli:.4f},0.15,{m:.3f}\n")
