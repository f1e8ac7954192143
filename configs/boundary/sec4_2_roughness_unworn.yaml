# Issue 8, REPRODUCTION.md (conclusion 2): configs/paper/sec4_2_roughness.yaml (Eq. 21, R0 = 1, 0.005 mm,
# the paper's 21 x 2500 cells of 0.8 mm (2 m), 50 passages of wheel 1 at 22.222 m/s, wear scale 200,
# jin2005_fig5) with the other reading of the rail outside the analysed area: the dynamics see an unworn,
# smooth rail before and after it (rail.ends_seen_by_dynamics: unworn, old name smooth), so the wheel enters the worn area
# over a step that deepens every passage. make -j2 boundary-readings.
name: sec4_2_roughness_unworn
passages: 50
rail: {ends_seen_by_dynamics: unworn}
wear: {scale: 200}
dynamics: {parameter_set: jin2005_fig5}
irregularities:
  - {kind: roughness, peak_to_valley_m: 0.005e-3, seed: 1}
