# The 81.92 mm corrugation of Sec. 4.1 at four speeds, 10 passages each (the scenario's wear scale 100):
# corrugate sweep configs/sweeps/sec4_1_speeds.yaml -o runs/sec4_1_speeds
# 22.222 m/s passes 81.92 mm at the track's 271 Hz; the others at 220-305 Hz.
base: ../paper/sec4_1_periodic_81_92mm.yaml
vary:
  speed.constant_m_per_s: [18.0, 20.0, 22.222, 25.0]
  passages: [10]
mode: product
