#pragma once
// Sampled output of a run: column 0 is time_s, then one column per channel.
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

namespace railcar {

class TimeSeries {
 public:
  TimeSeries() = default;
  explicit TimeSeries(std::vector<std::string> channel_names);  // without "time_s"

  /// Appends one sample; values.size() must equal channelNames().size().
  void append(double time_s, const std::vector<double>& values);
  /// Room for `samples` samples in every column (appending up to that many then allocates nothing).
  void reserve(std::size_t samples);

  std::size_t size() const { return time_.size(); }
  const std::vector<double>& time() const { return time_; }
  const std::vector<std::string>& channelNames() const { return names_; }
  bool has(const std::string& name) const { return index_.count(name) != 0; }
  /// Throws railcar::Error naming the channel if it does not exist.
  const std::vector<double>& column(const std::string& name) const;
  const std::vector<double>& column(std::size_t i) const { return columns_[i]; }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<double> time_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace railcar
