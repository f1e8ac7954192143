# The Timoshenko rail of paper_timoshenko_5k.yaml with the residual (static) flexibility of its modes above
# 5 kHz at the load point and the pads: between the peaks within a few per cent of the track without modes
# (docs/dynamics.md, The truncated modes' residual flexibility).
name: paper_timoshenko_5k_residual
rail: {beam: timoshenko, highest_mode_Hz: 5000, residual_flexibility: true}
