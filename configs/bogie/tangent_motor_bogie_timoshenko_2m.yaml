# The motor bogie of tangent_motor_bogie_timoshenko.yaml (everything else the same) on an analysed rail of
# 2.0 m instead of 0.36 m: the growth estimator then fits over whole sleeper pitches (three 0.6 m windows,
# and two on the length check's 2/3 of the rail: at least 1.83 m needed), where the Timoshenko rail's local
# rate, which varies over each pitch, averages out; on 0.36 m almost no point of its map resolves
# (docs/growth.md, "Tangent track with a driven bogie", "The map on 2.0 m"; `make bogie-tangent-map-2m`).
name: tangent_motor_bogie_timoshenko_2m
passages: 1
rail: {analysed_length_m: 2.0, run_in_length_m: 1.0, ends_seen_by_dynamics: held, beam: timoshenko, highest_mode_Hz: 5000}
wear: {scale: 100}
dynamics: {parameter_set: jin2005_fig5, static_wheel_load_N: 66843.0}
contact: {wheel_radius_m: 0.4575}
creepage: {longitudinal: 0.0, lateral: 0.0, spin_per_m: 0.0, contact_angle_deg: 0.0, rolling_radius_m: 0.4575}
vehicle: {axle_positions_m: [0.0, 2.5]}
wheelset: {rails: both, rotation: free, drive_torque_N_m: 2752.3, wheel_polar_inertia_kg_m2: 80.0}
