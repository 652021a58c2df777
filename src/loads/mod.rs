//! Running loads (aerodynamic, inertia, point masses), exact integration of V, M, T along the
//! span, sweep resolution, and the per-station envelope with its critical cases (DESIGN §5).
