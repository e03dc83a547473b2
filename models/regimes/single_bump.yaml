# Single bump (AAR M-1001 Ch. XI; docs/regimes.md): the shipped 1-in versine bump on both rails,
# 20 ft long, 50 ft ahead of the leading axle (models/tracks/single_bump.yaml). Each run covers
# the bump and the car (50 + 20 + 45 ft) and 3 s of ring-down.
schema: railcar-regime-1
name: single_bump
description: "one 1-in versine bump, 20 ft long, both rails, 10-70 mph"
track: single_bump
speeds_mph: {min: 10, max: 70, step: 5}
run: {mode: distance, distance_ft: 115, settle_s: 3}
output_interval_s: 0.01
freight_location: cg
initial_equilibrium: track_at_start
criteria: [wheel_unloading, truck_side_unloading, suspension_travel, centerplate_separation, carbody_vertical_accel,
           freight_vertical_accel]
