# Issue 8, REPRODUCTION.md (Fig. 9, Fig. 11): configs/paper/sec4_1_periodic_120mm.yaml (Eq. 20, l1 = 0.12 m,
# l2 = 28 mm, b0 = 0.0005 mm, 0.6 m, 100 passages of wheel 1 at 22.222 m/s, wear scale 100, jin2005_fig5)
# with the other reading of the rail outside the analysed area: the dynamics see an unworn, smooth rail
# before and after it (rail.ends_seen_by_dynamics: unworn, old name smooth). make -j2 boundary-readings.
name: sec4_1_periodic_120mm_unworn
passages: 100
rail: {analysed_length_m: 0.6, ends_seen_by_dynamics: unworn}
wear: {scale: 100}
dynamics: {parameter_set: jin2005_fig5}
irregularities:
  - {kind: periodic, wavelength_m: 0.12, width_m: 0.028, amplitude_m: 0.0005e-3}
