# One wheelset of the motor bogie of tangent_motor_bogie_euler.yaml alone, everything else the same (what the
# second wheelset changes; docs/growth.md, "Tangent track with a driven bogie"): one free wheelset on both rails
# of the paper's track (jin2005_fig5, ends held), the paper's Euler rail (100 modes on 60 m, to 1442 Hz), driven.
# The bogie: Zhai, Vehicle-Track Coupled Dynamics, Appendix Table 6, passenger car: semi-wheelbase
# 1.25 m (axles 2.5 m apart), car body 40560 kg, bogie frames 3175 kg, wheelsets 1900 kg, so a static wheel
# load of (40560 + 2 x 3175 + 4 x 1900) x 9.81 / 8 = 66843 N (axle load 13.6 t), wheel radius 0.4575 m,
# wheelset J 160 kg m^2 (80 per wheel); read in the public copy of the tables docs/dynamics.md cites for J.
# The quarter car's masses and suspension stay the paper's; the static load, the wheel radius (the contact's
# and the rolling radius) and J are the table's.
# Traction: each wheel carries Fx = 0.15 mu N = 0.15 x 0.3 x 66843 N = 3007.9 N, so each axle is driven at
# T = 2 Fx r0 = 2 x 3007.9 x 0.4575 = 2752.3 N m.
# Tangent track: no curve (zero creepages, contact angle 0, both wheels on r0). The growth map adds the probe.
name: tangent_motor_wheelset_euler
passages: 1
rail: {analysed_length_m: 0.36, run_in_length_m: 1.0, ends_seen_by_dynamics: held}
wear: {scale: 100}
dynamics: {parameter_set: jin2005_fig5, static_wheel_load_N: 66843.0}
contact: {wheel_radius_m: 0.4575}
creepage: {longitudinal: 0.0, lateral: 0.0, spin_per_m: 0.0, contact_angle_deg: 0.0, rolling_radius_m: 0.4575}
vehicle: {axle_positions_m: [0.0]}
wheelset: {rails: both, rotation: free, drive_torque_N_m: 2752.3, wheel_polar_inertia_kg_m2: 80.0}
