# Bounce mode at 60 mph: paper section 6.3, Table 4 (IIT column). Bands and expectations:
# docs/validation.md.
schema: railcar-validation-1
name: table4_bounce
title: "Bounce mode at 60 mph (section 6.3, Table 4)"
scenario: bounce
speed_mph: 60
critical_speed_search_mph: none
duration_s: 3
freight_location: cg
spectrum_start_s: 0
report_figures: true                 # draw this case's figures into docs/validation.md
quantities:
  max_centerplate_front:
    metric: summary:/max_centerplate_front_lb
    paper: 215000
    paper_source: "Table 4 I.a"
    band_kind: relative
    band: 0.20
    expected: fail
    reason: "the peak comes from spring bottoming, whose severity follows the bounce amplitude and so the damping; expected to fail: at 60 mph the equivalent viscous coefficient 172/f with f = V/RL is 76 lb s/in, about 5% damping (docs/model.md choice 11, known difference)"
  max_centerplate_rear:
    metric: summary:/max_centerplate_rear_lb
    paper: 205000
    paper_source: "Table 4 I.b"
    band_kind: relative
    band: 0.20
    expected: fail
    reason: "as the front plate"
  response_cycles_front:
    metric: summary:/centerplate_front_response_cycles
    paper: 6
    paper_source: "Table 4 I.c"
    band_kind: absolute
    band: 2
    expected: fail
    reason: "counted from a plot; the number of ringing cycles after the bumps follows the damping (expected to fail as above)"
  response_cycles_rear:
    metric: summary:/centerplate_rear_response_cycles
    paper: 6
    paper_source: "Table 4 I.c"
    band_kind: absolute
    band: 2
    expected: fail
    reason: "as the front plate"
  bottomings_right_front:
    metric: summary:/spring_bottoming_events/front_right/count
    paper: 2
    paper_source: "Table 4 II.a"
    band_kind: absolute
    band: 1
    expected: fail
    reason: "counts of an event driven by the bounce amplitude; expected to fail with the low damping (choice 11)"
  bottomings_right_rear:
    metric: summary:/spring_bottoming_events/rear_right/count
    paper: 2
    paper_source: "Table 4 II.a"
    band_kind: absolute
    band: 1
    expected: fail
    reason: "as the front group"
  interval_right_front:
    metric: summary:/interval_between_bottomings_s/front_right/0
    paper: 0.5
    paper_source: "Table 4 II.b"
    band_kind: absolute
    band: 0.1
    expected: pass
    reason: "set by the bump period RL/V = 0.443 s and the bounce frequency, not by the damping"
  interval_right_rear:
    metric: summary:/interval_between_bottomings_s/rear_right/0
    paper: 0.5
    paper_source: "Table 4 II.b"
    band_kind: absolute
    band: 0.1
    expected: pass
    reason: "as the front group"
