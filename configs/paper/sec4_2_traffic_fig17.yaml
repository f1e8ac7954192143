# Sec. 4.2, Figs. 17-18: the roughness of Eq. (21) under one day of traffic, 50 trains from 70 to
# 90 km/h in nine classes (the project's reading of the bar heights, see corrugate.config), shuffled.
name: sec4_2_traffic_fig17
passages: 50
speed:
  traffic: {preset: jin2005_fig17, order: shuffled, seed: 0}
irregularities:
  - {kind: roughness, peak_to_valley_m: 0.005e-3, seed: 1}
