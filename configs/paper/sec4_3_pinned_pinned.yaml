# Sec. 4.3, Eq. (24), Figs. 23-25: FL* modulated at f = 271 Hz (lambda0 = v / f = 81.9 mm at
# 22.222 m/s), 20 passages.
name: sec4_3_pinned_pinned
passages: 20
irregularities:
  - {kind: sleeper_flexibility, pinned_pinned_frequency_Hz: 271.0}
