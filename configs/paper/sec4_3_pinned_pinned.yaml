# Sec. 4.3, Eq. (24), Figs. 23-26: FL* modulated by [1 - cos(2 pi x / lambda0)], lambda0 = 81.9 mm
# (271 Hz at 22.222 m/s), smooth rail, 20 passages of wheel 1 at 22.222 m/s; results at 1, 5, 10, 20.
# Analysed length 2.4 m = 4 sleeper spans, starting above a sleeper, run-in 1 m.
# Parameter set jin2005_fig5, wear scale 500 (one simulated passage stands
# for 500 real ones: ~13 um of constant wear over the run, REPRODUCTION.md); ends held for the dynamics.
name: sec4_3_pinned_pinned
passages: 20
rail: {analysed_length_m: 2.4, ends_seen_by_dynamics: held}
wear: {scale: 500}
dynamics: {parameter_set: jin2005_fig5}
irregularities:
  - {kind: sleeper_flexibility, pinned_pinned_wavelength_m: 0.0819}
