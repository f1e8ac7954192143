# Is the wear scale a cause of REPRODUCTION.md's conclusion 2b? The sec4_2_roughness case (Eq. 21, R0 = 1,
# 0.005 mm, jin2005_fig5, 22.222 m/s) over 1.2 m, for 10 000 real passages: 50 passages at wear scale 200.
# roughness_wear_scale_200 and _20 give the same numbers after the same real passages if one simulated
# passage may stand for S real ones. make -j2 check-wear-scale (30 min on 2 cores: the S = 20 run).
name: roughness_wear_scale_200
passages: 50
rail: {analysed_length_m: 1.2, ends_seen_by_dynamics: held}
wear: {scale: 200}
dynamics: {parameter_set: jin2005_fig5}
irregularities:
  - {kind: roughness, peak_to_valley_m: 0.005e-3, seed: 1}
