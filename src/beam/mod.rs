//! Beam finite elements of the wing box: Euler–Bernoulli bending and St Venant torsion on the
//! station grid, static deflection and twist, natural frequencies.
