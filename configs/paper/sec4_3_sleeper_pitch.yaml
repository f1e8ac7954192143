# Sec. 4.3, Figs. 20-22: smooth rail, track flexibility FL* of Eqs. (22-23) from the track model's
# static deflection within a sleeper span, 10 passages at 33.33 m/s.
name: sec4_3_sleeper_pitch
passages: 10
speed: {constant_m_per_s: 33.33}
irregularities:
  - {kind: sleeper_flexibility}
