# Service-worthiness criteria from public literature (docs/regimes.md "Criteria").
#
#   VERIFY AGAINST THE CURRENT STANDARD BEFORE CERTIFICATION USE.
#
# The numbers of AAR M-1001 Chapter XI are licensed and were not available to us. Each limit
# below cites the public text it comes from; a licensee corrects a value by editing its
# `limit:` (or `window_s:`) line. `limit: none` = reported in the results, never judged (no
# public freight-car limit was found). Evaluations and quantities: docs/regimes.md.
#
# Public sources:
#   [238C]  49 CFR Part 238, Appendix C, "Suspension System Safety Performance Standards" (Tier II
#           passenger equipment; the same wheel/rail force quantities as a freight-car analysis):
#           (a) "for the time duration required to travel five feet": (1) single-wheel L/V <= Nadal's
#           limit with mu = 0.5; (3) the vertical wheel/rail force not <= 10 percent of the static
#           vertical wheel load; (4) the sum of the vertical wheel loads on one side of a truck not
#           <= 20 percent of the static vertical axle load; (5) truck-side L/V <= 0.6.
#   [M1001] AAR M-1001 Chapter XI (1987, revised 1993; public front matter, e.g.
#           scribd.com/document/507885207): the regimes (hunting, twist and roll, pitch and bounce,
#           yaw and sway, curving and spirals, longitudinal train action). Its criteria table is not
#           public; the 6-degree peak-to-peak roll limit and the 50-ms windows below are the values
#           commonly quoted from it in secondary literature and in the issue that asked for this
#           study (railcar issue 12): unverified.
schema: railcar-criteria-1
name: service worthiness, public literature
notice: verify against the current standard before certification use
criteria:
  carbody_roll:
    quantity: carbody_roll_deg
    evaluation: peak_to_peak              # within one excitation period (rail length / speed), else 1 s
    limit: 6.0                            # deg [M1001, secondary: unverified]
    source: "AAR M-1001 Ch. XI twist and roll, 6 deg peak to peak as quoted in secondary literature (unverified)"
  wheel_unloading:
    quantity: wheel_load_fraction
    evaluation: window_minimum
    window_s: 0.05                        # 50 ms [M1001, secondary]; [238C] uses the time to travel 5 ft
    limit: 0.10                           # [238C] (a)(3): not <= 10 % of the static wheel load
    source: "49 CFR 238 App. C (a)(3): 10 % of the static vertical wheel load; window 50 ms (M-1001 as quoted)"
  truck_side_unloading:
    quantity: truck_side_load_fraction
    evaluation: window_minimum
    window_s: 0.05
    limit: 0.20                           # [238C] (a)(4): 20 % of the static axle load = of the side's static load
    source: "49 CFR 238 App. C (a)(4): 20 % of the static vertical axle load (a truck side carries one axle load at rest)"
  wheel_lv:
    quantity: wheel_lv
    evaluation: window_maximum
    window_s: 0.05
    limit: 1.13                           # [238C] (a)(1) Nadal, flange angle 75 deg, mu 0.5: (tan 75 - 0.5)/(1 + 0.5 tan 75) = 1.128
    v_floor_fraction: 0.10                # below 10 % of static V the wheel-unloading criterion governs (docs/regimes.md "L/V")
    source: "49 CFR 238 App. C (a)(1): Nadal's limit, mu = 0.5, flange angle 75 deg (AAR-1B wheel): 1.13"
  truck_side_lv:
    quantity: truck_side_lv
    evaluation: window_maximum
    window_s: 0.05
    limit: 0.6                            # [238C] (a)(5)
    v_floor_fraction: 0.20                # the truck-side unloading limit
    source: "49 CFR 238 App. C (a)(5): truck-side L/V 0.6"
  suspension_travel:
    quantity: suspension_travel_fraction
    evaluation: maximum
    limit: 1.0                            # 1 = the spring group goes solid (derived, docs/regimes.md): no standard's number
    source: "physical limit: the reserve to solid used up (spring bottoming, the paper's Table 4 row II.a)"
  centerplate_separation:
    quantity: centerplate_separation
    evaluation: longest_interval
    limit: none
    source: "reported: no public limit found"
  sidebearing_load:
    quantity: sidebearing_load_lb
    evaluation: maximum
    limit: none
    source: "reported: no public limit found"
  carbody_vertical_accel:
    quantity: carbody_vertical_accel_g
    evaluation: peak
    limit: none
    source: "reported: no public freight-car limit found (49 CFR 213.345's 0.55 g p-p is a passenger ride limit)"
  carbody_lateral_accel:
    quantity: carbody_lateral_accel_g
    evaluation: peak
    limit: none
    source: "reported: no public freight-car limit found (49 CFR 213.345's 0.3 g p-p is a passenger ride limit)"
  freight_vertical_accel:
    quantity: freight_vertical_accel_g
    evaluation: peak
    limit: none
    source: "reported: the lading's environment (docs/lading.md)"
  freight_lateral_accel:
    quantity: freight_lateral_accel_g
    evaluation: peak
    limit: none
    source: "reported: the lading's environment (docs/lading.md)"
