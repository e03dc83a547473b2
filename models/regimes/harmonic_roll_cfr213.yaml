# The 49 CFR 213.63 footnote-2 harmonics case at its limit (docs/regimes.md): seven low joints on
# staggered 39-ft rails, cross-level differences of 1 1/4 in on six consecutive joint pairs
# (models/tracks/harmonic_roll.yaml: 3 cycles of a 39-ft cross-level cosine from 60 ft). Each run
# covers the perturbation and the car (60 + 117 + 45 ft) and 3 s of ring-down.
schema: railcar-regime-1
name: harmonic_roll_cfr213
description: "213.63 footnote 2 harmonic cross level at the 1 1/4-in limit, 10-30 mph"
track: harmonic_roll
speeds_mph: {min: 10, max: 30, step: 1}
run: {mode: distance, distance_ft: 222, settle_s: 3}
output_interval_s: 0.01
freight_location: roof
initial_equilibrium: track_at_start
criteria: [carbody_roll, wheel_unloading, truck_side_unloading, wheel_lv, truck_side_lv, suspension_travel,
           centerplate_separation, sidebearing_load, carbody_lateral_accel, freight_lateral_accel]
