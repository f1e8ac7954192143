# sec4_1_track_free_wheelset.yaml (the Sec. 4.1 track, 0.6 m of analysed rail after 1 m of run-in, wear
# scale 100, jin2005_fig5, the paper's 600 m curve with Eq. (2)'s creepages, the free undriven wheelset on
# both rails) on contact.grid: converged (issue 23, item 6): every probe passage on the Richardson pair
# picked from the wheelset's steady rolling; `make converged-curve-map` (docs/growth.md, Converged passages).
name: sec4_1_track_free_wheelset_converged
passages: 1
rail: {analysed_length_m: 0.6, ends_seen_by_dynamics: held}
wear: {scale: 100}
dynamics: {parameter_set: jin2005_fig5}
wheelset: {rails: both, rotation: free}
contact: {grid: converged}
