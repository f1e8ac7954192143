# The free wheelset braking at 80 km/h on the paper's curve (Eq. 2), smooth rails, low friction, Coulomb 0.1, braking with 6 kN m (9.39 kN m is more than mu 0.1 carries);
# each passage's twist rate seeded by 0.1 rad/s (a twist of about 0.33 mrad at 48 Hz, near the falling law's
# limit cycle): the wear the creep-damped torsion leaves on both rails over 10 passages (docs/friction.md,
# "Roll-slip"; make friction-torsion-wear). Wear scale 1: each simulated passage is one real one.
name: braking_seeded_low01
passages: 10
rail: {analysed_length_m: 1.0, run_in_length_m: 0.3}
speed: {constant_m_per_s: 22.222}
wear: {scale: 1}
dynamics: {parameter_set: jin2005_fig5}
contact: {friction: 0.1}
wheelset: {rails: both, rotation: free, drive_torque_N_m: -6000, initial_twist_rate_rad_per_s: 0.1}
