# Yaw and sway (AAR M-1001 Ch. XI regime; docs/regimes.md): ten cycles of a 39-ft alignment
# cosine (both rails), 1.25 in peak to peak [a chosen amplitude: the 213.63 footnote-2 harmonic
# cross-level figure applied to alignment; not a standard's number], from 20 ft ahead of the
# leading axle. Each run covers the perturbation and the car (20 + 390 + 45 ft) and 2 s more.
schema: railcar-regime-1
name: yaw_and_sway
description: "ten 39-ft alignment cosines of 1.25 in peak to peak, 20-70 mph"
track:
  source: perturbation
  type: cosines
  channel: alignment
  amplitude_in: 1.25
  wavelength_ft: 39
  cycles: 10
  at_ft: 20
speeds_mph: {min: 20, max: 70, step: 5}
run: {mode: distance, distance_ft: 455, settle_s: 2}
output_interval_s: 0.01
freight_location: roof
initial_equilibrium: track_at_start
criteria: [wheel_lv, truck_side_lv, wheel_unloading, carbody_roll, carbody_lateral_accel, freight_lateral_accel]
