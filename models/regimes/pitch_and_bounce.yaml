# Pitch and bounce (AAR M-1001 Ch. XI regime; docs/regimes.md): in-phase 39-ft rail joints (App.
# C-5 bounce phasing) of the rocking case's 3/4-in rectified sine (sections 3.4, 6.2), for the
# whole run (the listing's bounce case, models/tracks/paper_bounce.yaml, ramps 1.5 in and ends at
# 1.728 s: a transient, not a periodic input), speeds to 70 mph. Each speed runs until the car-body
# bounce amplitude per rail length is periodic (2 % over 4 cycles) or 15 s.
schema: railcar-regime-1
name: pitch_and_bounce
description: "in-phase 39-ft rail joints, 3/4-in rectified sine, 20-70 mph"
track:
  source: rail_joints
  amplitude_in: 0.75                      # S: sections 3.4, 6.2
  stagger: in_phase                       # App. C-5, bounce
  shape: rectified_sine
speeds_mph: {min: 20, max: 70, step: 2.5}
run:
  mode: steady_state
  channel: carbody_vertical_in
  tolerance: 0.02
  cycles: 4
  max_duration_s: 15
output_interval_s: 0.01
freight_location: cg
initial_equilibrium: track_at_start
criteria: [wheel_unloading, truck_side_unloading, suspension_travel, centerplate_separation, carbody_vertical_accel,
           freight_vertical_accel]
