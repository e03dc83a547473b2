# The tangent-track service-worthiness suite (docs/regimes.md): the dynamic regimes of AAR M-1001
# Ch. XI that the 27-DOF model can represent, plus the 49 CFR 213.63 harmonics case, judged
# against models/criteria/service_worthiness.yaml (public literature: VERIFY AGAINST THE CURRENT
# STANDARD BEFORE CERTIFICATION USE). 87 cases (21 + 21 + 13 + 21 + 11 speeds), about 1100 simulated
# seconds (docs/regimes.md).
schema: railcar-suite-1
name: tangent-track
description: "twist and roll, pitch and bounce, yaw and sway, single bump, 213.63 harmonics"
criteria: service_worthiness
regimes: [twist_and_roll, pitch_and_bounce, yaw_and_sway, single_bump, harmonic_roll_cfr213]
not_modeled:
  - regime: hunting
    reason: "needs wheel-rail creep forces and wheel conicity; the model's trucks are tied to the rails by linear lateral track springs only (docs/model.md), so a kinematic oscillation cannot arise"
  - regime: curving (steady and dynamic)
    reason: "needs curved track with superelevation and wheel-rail creep and flange forces; railcar's track is tangent (src/track)"
  - regime: spiral negotiation
    reason: "needs the twist of a spiral together with curvature and creep forces; a twist alone on tangent track is the twist-and-roll regime"
  - regime: longitudinal train action
    reason: "needs a train model (buff and draft through couplers); the model has one car with a prescribed coupler displacement only"
