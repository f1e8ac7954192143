# The free wheelset braking at 80 km/h on the paper's curve (Eq. 2), smooth rails, a friction modifier's rising characteristic 0.18 -> 0.25;
# each passage's twist rate seeded by 0.1 rad/s (a twist of about 0.33 mrad at 48 Hz, near the falling law's
# limit cycle): the wear the creep-damped torsion leaves on both rails over 10 passages (docs/friction.md,
# "Roll-slip"; make friction-torsion-wear). Wear scale 1: each simulated passage is one real one.
name: braking_seeded_rising
passages: 10
rail: {analysed_length_m: 1.0, run_in_length_m: 0.3}
speed: {constant_m_per_s: 22.222}
wear: {scale: 1}
dynamics: {parameter_set: jin2005_fig5}
contact: {friction: {law: exponential, fkin: 0.25, fexp1: -0.07, sabsh1_m_per_s: 0.1}}
wheelset: {rails: both, rotation: free, drive_torque_N_m: -9390, initial_twist_rate_rad_per_s: 0.1}
