# Twist and roll (AAR M-1001 Ch. XI regime; docs/regimes.md): half-staggered 39-ft rail joints,
# the paper's 3/4-in rectified sine with the left-rail lateral input 1/2 (App. C-5, the rocking
# input: cross level alternating every 19.5 ft, a 39-ft roll wavelength), speeds through the
# roll resonance (the paper's critical speed 17.5 mph, section 6.3). Each speed runs until the
# roll amplitude per rail length is periodic (2 % over 4 cycles) or 20 s.
schema: railcar-regime-1
name: twist_and_roll
description: "half-staggered 39-ft rail joints (the paper's rocking input), 10-30 mph"
track: paper_rocking
speeds_mph: {min: 10, max: 30, step: 1}
run:
  mode: steady_state
  channel: carbody_roll_deg
  tolerance: 0.02
  cycles: 4
  max_duration_s: 20
output_interval_s: 0.01
freight_location: roof                    # section 7.2 case 1
initial_equilibrium: track_at_start
criteria: [carbody_roll, wheel_unloading, truck_side_unloading, wheel_lv, truck_side_lv, suspension_travel,
           centerplate_separation, sidebearing_load, carbody_lateral_accel, freight_lateral_accel]
