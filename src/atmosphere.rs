//! International Standard Atmosphere (ICAO Doc 7488/3, US Standard Atmosphere 1976) to 20 km,
//! and EAS/TAS/Mach conversions.
