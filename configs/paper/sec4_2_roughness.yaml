# Sec. 4.2, Figs. 13-16: stochastic roughness of Eq. (21) (R0 = 1), 0.005 mm peak to valley, on
# 21 x 2500 cells of 0.8 mm; 50 passages of wheel 1 at 22.222 m/s.
name: sec4_2_roughness
passages: 50
irregularities:
  - {kind: roughness, peak_to_valley_m: 0.005e-3, seed: 1}
