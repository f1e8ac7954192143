# Sec. 4.1, Fig. 9(b), Figs. 10-12: an initial corrugation of 81.92 mm (passing frequency 271 Hz at
# 22.222 m/s), b0 = 0.0005 mm, l2 = 28 mm, 100 passages of wheel 1 over 2 m. Other wavelengths of the
# paper: 0.040, 0.120 and 0.18696 m.
name: sec4_1_periodic_81_92mm
passages: 100
irregularities:
  - {kind: periodic, wavelength_m: 0.08192, width_m: 0.028, amplitude_m: 0.0005e-3}
