# Sec. 4.1, Fig. 9(c): initial periodic corrugation of Eq. (20), l1 = 0.120 m, l2 = 28 mm, b0 = 0.0005 mm,
# 100 passages of wheel 1 at 22.222 m/s (passing frequency 185.2 Hz); results at 1, 10, 50, 100.
# Parameter set jin2005_fig5 (whole-sleeper mass: impulse peaks 119.0 and 282.9 Hz, the reading that reproduces Fig. 5).
# Wear scale 100: one simulated passage stands for 100 real ones (~1.3 um of constant wear each, ~13 um
# in 100 passages; the paper's ~1.3 nm per real passage would change the 2 um corrugation by ~0.06 %
# in 100 passages; larger scales widen the worn groove until the contact leaves the 21 x 21 grid,
# see REPRODUCTION.md). Ends held for the dynamics (rail.ends_seen_by_dynamics) so the constant wear is
# no step at the start of the analysed rail.
# Analysed length 0.6 m (3 to 15 wavelengths; 37 Hz spectral bins), run-in 1 m, the fast solver: sized
# for make paper within 15 minutes on 2 cores.
name: sec4_1_periodic_120mm
passages: 100
rail: {analysed_length_m: 0.6, ends_seen_by_dynamics: held}
wear: {scale: 100}
dynamics: {parameter_set: jin2005_fig5}
irregularities:
  - {kind: periodic, wavelength_m: 0.120, width_m: 0.028, amplitude_m: 0.0005e-3}
