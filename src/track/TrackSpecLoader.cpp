#include "track/TrackSpecLoader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/Error.h"

namespace railcar {

namespace fs = std::filesystem;
using yaml::Bound;
using yaml::YamlMap;

namespace {

constexpr const char* kSchema = "railcar-track-1";
constexpr double kInPerFt = 12.0;

double optional(YamlMap& m, const std::string& key, Bound bound, const std::string& unit, double fallback) {
  return m.has(key) ? m.number(key, bound, unit) : fallback;
}

/// A whole number >= lo.
long wholeNumber(YamlMap& m, const std::string& key, long lo, long hi) {
  const double x = m.number(key, Bound::Finite, "");
  if (!(x >= double(lo) && x <= double(hi) && std::floor(x) == x)) {
    m.reportError(key, "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                           ", got " + yaml::formatNumber(x));
    return lo;
  }
  return long(x);
}

std::string resolveRelative(const std::string& file, const std::string& base_file) {
  if (file.empty() || fs::path(file).is_absolute() || base_file.empty()) return file;
  const fs::path candidate = fs::path(base_file).parent_path() / file;
  std::error_code ec;
  if (fs::exists(candidate, ec)) return candidate.string();
  return file;
}

RailJointsSpec readRailJoints(YamlMap& m) {
  RailJointsSpec j;
  j.amplitude_in = m.nonNegative("amplitude_in", "in");
  j.rail_length_in = optional(m, "rail_length_ft", Bound::Positive, "ft", 0.0) * kInPerFt;
  if (m.has("shape"))
    j.shape = m.choice<JointShape>("shape", {{"rectified_sine", JointShape::RectifiedSine},
                                             {"versine", JointShape::Versine},
                                             {"half_cosine", JointShape::HalfCosine}});
  j.joint_length_in = optional(m, "joint_length_ft", Bound::Positive, "ft", 0.0) * kInPerFt;
  j.stagger = m.choice<JointStagger>("stagger", {{"half_staggered", JointStagger::HalfStaggered},
                                                 {"in_phase", JointStagger::InPhase},
                                                 {"offset", JointStagger::Offset}});
  if (j.stagger == JointStagger::Offset) j.stagger_offset_in = m.number("stagger_offset_ft", Bound::Finite, "ft") * kInPerFt;
  if (m.has("cycles")) j.cycles = int(wholeNumber(m, "cycles", 0, 1000000));
  j.amplitude_ramp_in_per_s = optional(m, "amplitude_ramp_in_per_s", Bound::NonNegative, "in/s", 0.0);
  j.input_end_s = optional(m, "input_end_s", Bound::NonNegative, "s", 0.0);
  j.lateral_to_vertical_ratio = optional(m, "lateral_to_vertical_ratio", Bound::NonNegative, "", 0.0);
  return j;
}

/// The scenario files' original `track:` mapping (App. C-5), every key required.
RailJointsSpec readLegacyRailJoints(YamlMap& m) {
  RailJointsSpec j;
  j.stagger = m.choice<JointStagger>(
      "stagger", {{"half_staggered", JointStagger::HalfStaggered}, {"in_phase", JointStagger::InPhase}});
  j.amplitude_in = m.nonNegative("amplitude_in", "in");
  j.amplitude_ramp_in_per_s = m.nonNegative("amplitude_ramp_in_per_s", "in/s");  // 0: no ramp
  j.input_end_s = m.nonNegative("input_end_s", "s");                             // 0: never ends
  j.lateral_to_vertical_ratio = m.nonNegative("lateral_to_vertical_ratio", "");
  return j;
}

MeasuredSpec readMeasured(YamlMap& m) {
  MeasuredSpec s;
  s.file = resolveRelative(m.string("file"), m.file());
  s.spacing_in = optional(m, "spacing_ft", Bound::Positive, "ft", 0.0) * kInPerFt;
  const bool lo = m.has("band_min_wavelength_ft"), hi = m.has("band_max_wavelength_ft");
  if (lo || hi) {
    s.band_min_wavelength_in = m.positive("band_min_wavelength_ft", "ft") * kInPerFt;
    s.band_max_wavelength_in = m.positive("band_max_wavelength_ft", "ft") * kInPerFt;
    if (s.band_max_wavelength_in <= s.band_min_wavelength_in)
      m.reportError("band_max_wavelength_ft", "expected a number greater than band_min_wavelength_ft");
  }
  if (m.has("start_ft")) {
    s.start_given = true;
    s.start_in = m.number("start_ft", Bound::Finite, "ft") * kInPerFt;
  }
  if (m.has("past_end"))
    s.past_end = m.choice<PastEnd>("past_end", {{"error", PastEnd::Error}, {"smooth", PastEnd::Smooth}});
  s.scale = optional(m, "scale", Bound::NonNegative, "", 1.0);
  return s;
}

RandomChannel channelNamed(YamlMap& m, const std::string& name) {
  if (name == "surface") return RandomChannel::Surface;
  if (name == "cross_level") return RandomChannel::CrossLevel;
  if (name == "alignment") return RandomChannel::Alignment;
  if (name == "gauge") return RandomChannel::Gauge;
  m.reportError("channels", "expected a list of: surface, cross_level, alignment, gauge; got \"" + name + "\"");
  return RandomChannel::Surface;
}

RandomSpec readRandom(YamlMap& m) {
  RandomSpec r;
  r.fra_class = int(wholeNumber(m, "class", 1, 6));
  r.seed = std::uint64_t(wholeNumber(m, "seed", 0, (1L << 53)));
  r.min_wavelength_in = optional(m, "min_wavelength_ft", Bound::Positive, "ft", 3.0) * kInPerFt;
  r.max_wavelength_in = optional(m, "max_wavelength_ft", Bound::Positive, "ft", 300.0) * kInPerFt;
  if (r.max_wavelength_in <= r.min_wavelength_in)
    m.reportError("max_wavelength_ft", "expected a number greater than min_wavelength_ft");
  r.period_in = optional(m, "period_ft", Bound::Positive, "ft", 52800.0) * kInPerFt;
  if (r.period_in < r.max_wavelength_in) m.reportError("period_ft", "expected a number no less than max_wavelength_ft");
  if (m.has("channels")) {
    const std::optional<YAML::Node> node = m.value("channels");
    r.channels.clear();
    if (!node->IsSequence() || node->size() == 0) {
      m.reportError("channels", "expected a list of: surface, cross_level, alignment, gauge; got " + yaml::describe(*node));
    } else {
      for (const YAML::Node& c : *node) r.channels.push_back(channelNamed(m, c.IsScalar() ? c.Scalar() : "?"));
    }
  }
  r.scale = optional(m, "scale", Bound::NonNegative, "", 1.0);
  return r;
}

PerturbationSpec readPerturbation(YamlMap& m) {
  PerturbationSpec p;
  p.kind = m.choice<PerturbationKind>("type", {{"bump", PerturbationKind::Bump},
                                               {"cosines", PerturbationKind::Cosines},
                                               {"warp", PerturbationKind::Warp},
                                               {"runoff", PerturbationKind::Runoff}});
  if (p.kind != PerturbationKind::Warp)
    p.channel = m.choice<TrackChannel>("channel", {{"surface", TrackChannel::Surface},
                                                   {"cross_level", TrackChannel::CrossLevel},
                                                   {"left_vertical", TrackChannel::LeftVertical},
                                                   {"right_vertical", TrackChannel::RightVertical},
                                                   {"alignment", TrackChannel::Alignment},
                                                   {"gauge", TrackChannel::Gauge},
                                                   {"left_alignment", TrackChannel::LeftAlignment},
                                                   {"right_alignment", TrackChannel::RightAlignment}});
  p.amplitude_in = m.number("amplitude_in", Bound::Finite, "in");
  p.at_in = m.number("at_ft", Bound::Finite, "ft") * kInPerFt;
  const char* length_key = p.kind == PerturbationKind::Cosines ? "wavelength_ft"
                           : p.kind == PerturbationKind::Warp  ? "base_length_ft"
                                                               : "length_ft";
  p.length_in = m.positive(length_key, "ft") * kInPerFt;
  if (p.kind == PerturbationKind::Bump && m.has("shape"))
    p.shape = m.choice<BumpShape>("shape", {{"versine", BumpShape::Versine},
                                            {"half_sine", BumpShape::HalfSine},
                                            {"triangle", BumpShape::Triangle}});
  if (p.kind == PerturbationKind::Cosines) p.cycles = int(wholeNumber(m, "cycles", 1, 1000000));
  return p;
}

void readSource(YamlMap& m, TrackSpec& spec) {
  {
    // a bad source name is reported as such, not as the unknown keys of the other sources
    const std::optional<YAML::Node> node = m.value("source");
    const std::string v = node && node->IsScalar() ? node->Scalar() : "";
    if (node && v != "rail_joints" && v != "measured" && v != "random" && v != "perturbation")
      throw InputError(m.file(), m.field("source"),
                       "expected one of: rail_joints, measured, random, perturbation; got " + yaml::describe(*node));
  }
  enum class Kind { RailJoints, Measured, Random, Perturbation };
  const Kind kind = m.choice<Kind>("source", {{"rail_joints", Kind::RailJoints},
                                             {"measured", Kind::Measured},
                                             {"random", Kind::Random},
                                             {"perturbation", Kind::Perturbation}});
  switch (kind) {
    case Kind::RailJoints: spec.rail_joints.push_back(readRailJoints(m)); break;
    case Kind::Measured: spec.measured.push_back(readMeasured(m)); break;
    case Kind::Random: spec.random.push_back(readRandom(m)); break;
    case Kind::Perturbation: spec.perturbations.push_back(readPerturbation(m)); break;
  }
}

MeasuredSpec measuredDefaults(const std::string& csv) {
  MeasuredSpec s;
  s.file = csv;
  return s;
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TrackSpec specFromText(const std::string& text, const std::string& base_file, const std::string& tracks_dir) {
  if (endsWith(text, ".csv")) {
    TrackSpec t;
    t.measured.push_back(measuredDefaults(resolveRelative(text, base_file)));
    t.source_file = t.measured.back().file;
    return t;
  }
  const std::string rel = resolveRelative(text, base_file);
  std::error_code ec;
  if (fs::is_regular_file(rel, ec)) return loadTrackSpec(rel, tracks_dir);
  if (text.find('/') == std::string::npos) {
    const std::string candidate = tracks_dir + "/" + text + ".yaml";
    if (fs::is_regular_file(candidate, ec)) return loadTrackSpec(candidate, tracks_dir);
  }
  const std::vector<std::string> names = availableTrackNames(tracks_dir);
  throw Error("track \"" + text + "\": no such file and no such track in " + tracks_dir +
              " (available: " + (names.empty() ? std::string("none") : yaml::joinNames(names)) + ")");
}

}  // namespace

std::vector<std::string> availableTrackNames(const std::string& tracks_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(tracks_dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml" && it->is_regular_file(ec)) names.push_back(it->path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

TrackSpec readTrackValue(YamlMap& m, const std::string& key, const std::string& tracks_dir) {
  TrackSpec spec;
  spec.source_file = m.file();
  const std::optional<YAML::Node> node = m.value(key);
  if (!node) return spec;
  const std::string field = m.field(key);
  if (node->IsScalar()) {
    try {
      return specFromText(node->Scalar(), m.file(), tracks_dir);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      m.reportError(key, e.what());
      return spec;
    }
  }
  if (node->IsSequence()) {
    if (node->size() == 0) m.reportError(key, "expected a non-empty list of track sources");
    std::size_t i = 0;
    for (const YAML::Node& item : *node) {
      if (item.IsScalar()) {   // a spec file or name, its sources added to the sum
        const TrackSpec part = specFromText(item.Scalar(), m.file(), tracks_dir);
        spec.rail_joints.insert(spec.rail_joints.end(), part.rail_joints.begin(), part.rail_joints.end());
        spec.measured.insert(spec.measured.end(), part.measured.begin(), part.measured.end());
        spec.random.insert(spec.random.end(), part.random.begin(), part.random.end());
        spec.perturbations.insert(spec.perturbations.end(), part.perturbations.begin(), part.perturbations.end());
        ++i;
        continue;
      }
      YamlMap child = YamlMap::nested(item, m.file(), field + "[" + std::to_string(i++) + "]");
      readSource(child, spec);
      child.finish();
    }
    return spec;
  }
  if (node->IsMap()) {
    YamlMap child = YamlMap::nested(*node, m.file(), field);
    bool has_source = false;
    for (auto it = node->begin(); it != node->end(); ++it)
      has_source = has_source || (it->first.IsScalar() && it->first.Scalar() == "source");
    if (has_source) readSource(child, spec);
    else spec.rail_joints.push_back(readLegacyRailJoints(child));
    child.finish();
    return spec;
  }
  m.reportError(key, "expected a track: a mapping with source:, a list of them, or a spec/geometry file name; got " +
                         yaml::describe(*node));
  return spec;
}

TrackSpec loadTrackSpec(const std::string& path, const std::string& tracks_dir) {
  YamlMap root = YamlMap::document(yaml::loadYamlFile(path), path);
  root.requireSchema(kSchema);
  root.string("name");
  if (root.has("description")) root.string("description");
  TrackSpec spec = readTrackValue(root, "track", tracks_dir);
  root.finish();
  spec.source_file = path;
  return spec;
}

TrackSpec trackFromArgument(const std::string& arg, const std::string& tracks_dir) {
  if (arg.empty()) throw ArgumentError("track", "expected a geometry file (*.csv), a track spec file or a name in " +
                                                   tracks_dir);
  try {
    return specFromText(arg, "", tracks_dir);
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw ArgumentError("track", e.what());
  }
}

}  // namespace railcar
