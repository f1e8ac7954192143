# configs/friction/braking_seeded_falling_memory.yaml on 0.4 mm along x (42 x 21 elements, the FFT path), one passage
# for time (about 12 min; docs/friction.md, "Roll-slip"; make friction-torsion-wear).
name: braking_seeded_falling_memory_04mm
passages: 1
rail: {analysed_length_m: 1.0, run_in_length_m: 0.3}
speed: {constant_m_per_s: 22.222}
wear: {scale: 1}
dynamics: {parameter_set: jin2005_fig5}
contact: {elements_x: 42, element_length_m: 0.0004, friction: {law: exponential, fkin: 0.18, fexp1: 0.12, sabsh1_m_per_s: 0.1, memory_distance_m: 3.0e-6, memory_slip_floor_m_per_s: 1.0e-3}}
wheelset: {rails: both, rotation: free, drive_torque_N_m: -9390, initial_twist_rate_rad_per_s: 0.1}
