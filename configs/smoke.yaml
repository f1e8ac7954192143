# Two passages over 0.24 m of rail with an initial periodic corrugation of 81.92 mm (Sec. 4.1),
# the paper's case otherwise (wheel 1, 22.222 m/s, Table 1 track). Runs in well under a minute.
# The wear scale makes one simulated passage stand for 1000 real ones, so that the change shows.
name: smoke
passages: 2
rail:
  analysed_length_m: 0.24
  run_in_length_m: 0.3
wear:
  scale: 1000
dynamics:
  overrides:
    rail_mode_count: 100
irregularities:
  - kind: periodic
    wavelength_m: 0.08192
    amplitude_m: 0.0005e-3
