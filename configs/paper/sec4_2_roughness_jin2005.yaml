# Sec. 4.2, Figs. 13-16: stochastic roughness of Eq. (21) (R0 = 1), 0.005 mm peak to valley, on the
# 21 x 1500 cells of 0.8 mm (1.2 m); 50 passages of wheel 1 at 22.222 m/s; results at 1, 10, 30, 50.
# Parameter set jin2005 (Table 1 as printed: impulse peaks 379 and 122 Hz), against sec4_2_roughness.yaml
# (jin2005_fig5), over 1.2 m (1500 of the paper's 2500 cells along, to fit make paper in 15 minutes).
# Wear scale 200: one simulated passage
# stands for 200 real ones (~13 um of constant wear over the run, REPRODUCTION.md); ends held for the dynamics.
name: sec4_2_roughness_jin2005
passages: 50
rail: {analysed_length_m: 1.2, ends_seen_by_dynamics: held}
wear: {scale: 200}
dynamics: {parameter_set: jin2005}
irregularities:
  - {kind: roughness, peak_to_valley_m: 0.005e-3, seed: 1}
