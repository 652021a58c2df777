//! Design speeds, V-n maneuver and gust envelopes, and the load-case matrix (DESIGN §6).
