# Rocking mode at the critical speed: paper section 6.3, Table 3 (IIT column), and the
# abstract's headline numbers. The case runs a speed sweep first and then the rocking
# scenario at the speed of maximum roll. Bands and expectations: docs/validation.md.
schema: railcar-validation-1
name: table3_rocking
title: "Rocking mode at the critical speed (section 6.3, Table 3; abstract)"
scenario: rocking
speed_mph: critical
critical_speed_search_mph: "14:22:0.5"
duration_s: 15
freight_location: roof
spectrum_start_s: 5
report_figures: true                 # draw this case's figures into docs/validation.md
quantities:
  critical_speed:
    metric: sweep:critical_speed_mph
    paper: 17.5
    paper_source: "section 6.3; abstract"
    band_kind: absolute
    band: 1.0
    expected: pass
    reason: "set by the roll natural frequency, i.e. by the paper's masses and stiffnesses, which we use; damping moves a resonance peak little; the paper reports speeds on a 0.5-mph grid"
  max_roll_pp:
    metric: summary:/max_roll_pp_deg
    paper: 11.4
    paper_source: "Table 3 row 1; abstract"
    band_kind: relative
    band: 0.20
    expected: pass
    reason: "a resonant amplitude scales with 1/damping, and the wedge damping of the paper's runs is not in the surviving listing (docs/model.md choices 11-12); 20% allows a damping ratio off by a fifth"
  time_of_max_roll:
    metric: summary:/time_of_max_roll_s
    paper: 8.6
    paper_source: "Table 3 row 2"
    band_kind: absolute
    band: 2.0
    expected: pass
    reason: "build-up time of a resonance, about 1/(zeta omega) = 2-3 s, depends on the damping and on the start (choice 14: the paper starts with a step)"
  max_centerplate_front:
    metric: summary:/max_centerplate_front_lb
    paper: 105000
    paper_source: "Table 3 row 3"
    band_kind: relative
    band: 0.15
    expected: pass
    reason: "static share 103 K lb is exact; the dynamic share follows the roll amplitude (20%) and is a small part of the total"
  first_centerplate_separation:
    metric: summary:/first_centerplate_separation_s
    paper: 5.0
    paper_source: "Table 3 row 4"
    band_kind: absolute
    band: 2.0
    expected: pass
    reason: "an event of the build-up: same reasoning as the time of maximum roll"
  max_bolster_front_lateral:
    metric: summary:/max_bolster_front_lateral_lb
    paper: 45000
    paper_source: "Table 3 row 5"
    band_kind: relative
    band: 0.25
    expected: pass
    reason: "lateral forces depend on the lateral wedge damping, which Appendix C leaves open (choice 12), and on when the gibs close"
  max_wheels_front_left:
    metric: summary:/max_wheels_front_left_lb
    paper: 138000
    paper_source: "Table 3 row 6"
    band_kind: relative
    band: 0.20
    expected: pass
    reason: "static share 55.8 K lb exact; the dynamic share follows the roll amplitude"
  first_wheel_lift:
    metric: summary:/first_wheel_lift_s
    paper: 5.4
    paper_source: "Table 3 row 7"
    band_kind: absolute
    band: 2.0
    expected: pass
    reason: "an event of the build-up: same reasoning as the time of maximum roll"
  longest_wheel_lift:
    metric: summary_max:/wheel_lift_durations_s
    paper: 0.3
    paper_source: "Table 3 row 8 (0.2-0.4 s); abstract"
    band_kind: absolute
    band: 0.1
    expected: pass
    reason: "the paper's own range, 0.2-0.4 s"
  max_wheel_load:
    metric: summary:/max_wheel_load_lb
    paper: 69000
    paper_source: "abstract (69,000 lb/wheel)"
    band_kind: relative
    band: 0.20
    expected: pass
    reason: "as the two-wheel load"
  freight_roof_lateral_pp:
    metric: summary:/freight_lateral_pp_g
    paper: 1.5
    paper_source: "section 7.2 case 1; abstract; Fig. 7-1a"
    band_kind: relative
    band: 0.30
    expected: pass
    reason: "the roof acceleration follows the roll amplitude (20%) and its harmonics, filtered by the overdamped cushion (zeta = 1.02); the value is read from a plot"
  freight_roof_lateral_frequency:
    metric: spectrum:freight_lateral_accel_g:dominant_frequency_hz
    paper: 0.64
    paper_source: "section 7.2 case 1; abstract; Fig. 7-2a"
    band_kind: relative
    band: 0.10
    expected: pass
    reason: "a forced response at the rail-joint frequency V/RL (0.658 Hz at 17.5 mph, 0.677 Hz at 18 mph); 10% covers the critical-speed band"
  freight_roof_lateral_amplitude:
    metric: spectrum:freight_lateral_accel_g:dominant_amplitude
    paper: 0.314
    paper_source: "section 7.2 case 1; Fig. 7-2a"
    band_kind: relative
    band: 0.30
    expected: pass
    reason: "as the p-p acceleration; the paper's FREQ analysed one 4.5-s period, we the steady part after 5 s"
