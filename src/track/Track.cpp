#include "track/Track.h"

#include <algorithm>
#include <cmath>

#include "track/MeasuredTrack.h"
#include "track/Perturbation.h"
#include "track/RailJoints.h"
#include "track/RandomTrack.h"

namespace railcar {

WheelBase wheelBase(const VehicleParameters& v, double speed) {
  WheelBase w;
  w.speed_in_per_s = speed;
  const double B1 = v.truck.axle_spacing_in, D = v.track.truck_center_distance_in;
  w.axle_behind_lead_in = {0.0, B1, D, D + B1};
  return w;
}

Track::Track(const TrackSpec& spec, const VehicleParameters& vehicle, double speed, double run_length_in)
    : wheels_(wheelBase(vehicle, speed)) {
  for (const RailJointsSpec& s : spec.rail_joints) sources_.push_back(std::make_unique<RailJoints>(s, vehicle, wheels_));
  for (const MeasuredSpec& s : spec.measured)
    sources_.push_back(std::make_unique<MeasuredTrack>(s, wheels_, run_length_in));
  for (const RandomSpec& s : spec.random) sources_.push_back(std::make_unique<RandomTrack>(s, wheels_));
  for (const PerturbationSpec& s : spec.perturbations) sources_.push_back(std::make_unique<Perturbation>(s, wheels_));
}

RailInputs Track::at(double t) const {
  RailInputs in;
  for (const auto& s : sources_) s->addInputs(t, in);
  return in;
}

RailPoint Track::geometry(double s_in) const {
  RailPoint sum;
  for (const auto& s : sources_) {
    const RailPoint p = s->geometry(s_in);
    sum.z_left += p.z_left; sum.z_right += p.z_right; sum.y_left += p.y_left; sum.y_right += p.y_right;
    sum.dz_left += p.dz_left; sum.dz_right += p.dz_right; sum.dy_left += p.dy_left; sum.dy_right += p.dy_right;
  }
  return sum;
}

}  // namespace railcar

namespace railcar {

std::vector<double> Track::kinkTimes(double t_end) const {
  std::vector<double> times;
  for (const auto& s : sources_) s->appendKinkTimes(t_end, times);
  std::sort(times.begin(), times.end());
  // one breakpoint for kinks closer than round-off (in-phase rails: left and right together);
  // well inside the 1e-12 s the integrator evaluates either side of a breakpoint at
  times.erase(std::unique(times.begin(), times.end(),
                          [](double a, double b) { return b - a <= 1e-13 * std::max(1.0, std::fabs(b)); }),
              times.end());
  return times;
}

}  // namespace railcar
