# Sec. 3.3, Fig. 5: the wheel passes a half-sine scratch 30 mm long and 0.01 mm deep; the linear
# spectrum of Delta P shows the track frequencies that are easily excited (paper: 118.67 and 271.27 Hz).
# Parameter set jin2005_fig5 (a whole sleeper's mass under each rail, docs/dynamics.md): the one
# reading of Table 1 found to reproduce both peaks; sec3_3_impulse_jin2005.yaml runs Table 1 as printed.
# Dynamics only (no contact solve, no wear): one passage over 4 m (180 ms at 22.222 m/s, 5.6 Hz bins).
name: sec3_3_impulse
passages: 1
rail:
  analysed_length_m: 4.0
  run_in_length_m: 1.0
dynamics:
  parameter_set: jin2005_fig5
  solve_contact: false
irregularities:
  - kind: scratch
    length_m: 0.03
    depth_m: 0.01e-3
    start_m: 0.2
