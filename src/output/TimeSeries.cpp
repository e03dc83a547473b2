#include "output/TimeSeries.h"

#include "core/Error.h"

namespace railcar {

TimeSeries::TimeSeries(std::vector<std::string> channel_names)
    : names_(std::move(channel_names)), columns_(names_.size()) {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    RAILCAR_CHECK(index_.emplace(names_[i], i).second, "TimeSeries",
                  "duplicate channel name '" + names_[i] + "'");
  }
}

void TimeSeries::append(double time_s, const std::vector<double>& values) {
  RAILCAR_CHECK(values.size() == names_.size(), "TimeSeries",
                "sample has " + std::to_string(values.size()) + " values, expected " +
                    std::to_string(names_.size()));
  time_.push_back(time_s);
  for (std::size_t i = 0; i < values.size(); ++i) columns_[i].push_back(values[i]);
}

void TimeSeries::reserve(std::size_t samples) {
  time_.reserve(samples);
  for (auto& c : columns_) c.reserve(samples);
}

const std::vector<double>& TimeSeries::column(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) throw Error("unknown channel '" + name + "'");
  return columns_[it->second];
}

}  // namespace railcar
