# Sec. 4.3, Figs. 20-22 (curve 2): smooth rail (w30 = 0), track flexibility FL* of Eqs. (22-23)
# (Delta FL from the track model's exact-beam static deflection within a 0.6 m sleeper span, Fig. 19,
# docs/dynamics.md), 10 passages of wheel 1 at 33.33 m/s.
# Analysed length 2.4 m = 4 sleeper spans, starting above a sleeper (simulation.prepare), run-in 1 m.
# Parameter set jin2005_fig5, wear scale 1000 (one simulated passage stands
# for 1000 real ones: ~13 um of constant wear over the run, REPRODUCTION.md); ends held for the dynamics.
name: sec4_3_sleeper_pitch_33_33
passages: 10
speed: {constant_m_per_s: 33.33}
rail: {analysed_length_m: 2.4, ends_seen_by_dynamics: held}
wear: {scale: 1000}
dynamics: {parameter_set: jin2005_fig5}
irregularities:
  - {kind: sleeper_flexibility}
