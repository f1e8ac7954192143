# A dipped weld on a smooth rail (issue 8): a raised-cosine dip 100 mm long and 0.02 mm deep across the
# whole width, 0.1 m into 0.8 m of analysed rail; wheel 1 of the paper at 22.222 m/s on the jin2005_fig5
# track (the Table 1 reading that reproduces both Fig. 5 peaks), 10 passages at wear scale 200 (one
# simulated passage stands for 200 real ones). The wheel rings the track at its natural frequencies
# downstream of the weld and the wear copies the ringing: `corrugate info` shows the undulation's RMS by
# distance from the weld, its dominant frequencies v/lambda against the track's natural frequencies, and
# its growth per passage; `corrugate plot FILE initiation` maps it. make dipped-weld (about 1 min).
name: dipped_weld
passages: 10
rail: {analysed_length_m: 0.8, run_in_length_m: 0.5}
wear: {scale: 200}
dynamics: {parameter_set: jin2005_fig5}
irregularities:
  - {kind: dip, start_m: 0.1, length_m: 0.1, depth_m: 0.02e-3}
