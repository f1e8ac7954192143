# The Sec. 4.1 track and rail without irregularity, for `corrugate growth` (make growth): the settings of
# configs/paper/sec4_1_periodic_*.yaml (0.6 m of analysed rail after 1 m of run-in, wear scale 100,
# parameter set jin2005_fig5, ends held for the dynamics, wheel 1, 22.222 m/s), so that a growth rate
# per passage compares directly with those 100-passage runs. The probe (Eq. 20, width 28 mm) is added
# by `corrugate growth`.
name: sec4_1_track
passages: 1
rail: {analysed_length_m: 0.6, ends_seen_by_dynamics: held}
wear: {scale: 100}
dynamics: {parameter_set: jin2005_fig5}
