#include "output/CsvWriter.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include "core/Error.h"

namespace railcar {
namespace {

namespace fs = std::filesystem;

std::string formatTime(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", t);
  return buf;
}

std::string systemReason(int err) { return std::strerror(err); }

/// A temporary file next to the destination; commit() renames it onto the
/// destination, the destructor removes it if commit() was never reached.
class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path) : path_(path) {
    static std::atomic<unsigned long> counter{0};
    const fs::path dest(path);
    if (dest.filename().empty()) throw Error("cannot write '" + path + "': not a file name");
    const fs::path dir = dest.has_parent_path() ? dest.parent_path() : fs::path(".");
    const std::string tmp_name = "." + dest.filename().string() + ".tmp-" +
                                 std::to_string(static_cast<long>(::getpid())) + "-" +
                                 std::to_string(counter.fetch_add(1));
    tmp_ = (dir / tmp_name).string();
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0) throw Error("cannot write '" + path_ + "': " + systemReason(errno));
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_) ::unlink(tmp_.c_str());
  }

  void write(const char* data, std::size_t size) {
    while (size > 0) {
      const ssize_t n = ::write(fd_, data, size);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw Error("cannot write '" + path_ + "': " + systemReason(errno));
      }
      data += n;
      size -= static_cast<std::size_t>(n);
    }
  }
  void write(const std::string& s) { write(s.data(), s.size()); }

  void commit() {
    if (::fsync(fd_) != 0 && errno != EINVAL && errno != EROFS) {
      throw Error("cannot write '" + path_ + "': " + systemReason(errno));
    }
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw Error("cannot write '" + path_ + "': " + systemReason(errno));
    if (::rename(tmp_.c_str(), path_.c_str()) != 0) {
      throw Error("cannot write '" + path_ + "': " + systemReason(errno));
    }
    committed_ = true;
  }

 private:
  std::string path_;
  std::string tmp_;
  int fd_ = -1;
  bool committed_ = false;
};

void appendNumber(std::string& out, double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, res.ptr);
}

std::string trim(const std::string& s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return s.substr(b, e - b);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos
                                                                        : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

bool parseDouble(const std::string& field, double& value) {
  const char* first = field.data();
  const char* last = field.data() + field.size();
  if (first != last && *first == '+') ++first;
  if (first == last) return false;
  const auto res = std::from_chars(first, last, value);
  return res.ec == std::errc() && res.ptr == last;
}

}  // namespace

void writeTimeSeriesCsv(const TimeSeries& series, const std::string& path) {
  const auto& names = series.channelNames();
  const auto& time = series.time();

  // Check everything before a file exists, so a bad run leaves nothing behind.
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (!std::isfinite(time[i])) {
      throw Error("time_s is not finite at sample " + std::to_string(i));
    }
    for (std::size_t c = 0; c < names.size(); ++c) {
      if (!std::isfinite(series.column(c)[i])) {
        throw Error("channel " + names[c] + " is not finite at t = " + formatTime(time[i]) + " s");
      }
    }
  }

  AtomicFile file(path);
  std::string buf;
  buf.reserve(1 << 20);
  buf += "time_s";
  for (const auto& n : names) {
    buf += ',';
    buf += n;
  }
  buf += '\n';
  for (std::size_t i = 0; i < time.size(); ++i) {
    appendNumber(buf, time[i]);
    for (std::size_t c = 0; c < names.size(); ++c) {
      buf += ',';
      appendNumber(buf, series.column(c)[i]);
    }
    buf += '\n';
    if (buf.size() > (1u << 20) - 4096) {
      file.write(buf);
      buf.clear();
    }
  }
  file.write(buf);
  file.commit();
}

TimeSeries readTimeSeriesCsv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "file", std::string("cannot open: ") + systemReason(errno));

  std::string line;
  std::size_t line_no = 0;
  // Header: the first non-empty line.
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!trim(line).empty()) {
      have_header = true;
      break;
    }
  }
  if (!have_header) throw InputError(path, "header", "the file is empty (expected a header line starting with time_s)");
  if (line_no == 1 && line.size() >= 3 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);

  std::vector<std::string> header = splitFields(line);
  if (header[0] != "time_s") {
    throw InputError(path, "header", "the first column must be time_s, found '" + header[0] + "'");
  }
  std::vector<std::string> names(header.begin() + 1, header.end());
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (names[c].empty()) {
      throw InputError(path, "header", "column " + std::to_string(c + 2) + " has an empty name");
    }
  }
  TimeSeries series;
  try {
    series = TimeSeries(names);
  } catch (const Error& e) {
    throw InputError(path, "header", e.what());
  }

  std::vector<double> values(names.size());
  double previous_t = 0.0;
  bool first_row = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const std::vector<std::string> fields = splitFields(line);
    const std::string where = "line " + std::to_string(line_no);
    if (fields.size() != header.size()) {
      throw InputError(path, where,
                       "expected " + std::to_string(header.size()) + " values (time_s and " +
                           std::to_string(names.size()) + " channels), found " +
                           std::to_string(fields.size()));
    }
    double t = 0.0;
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double v = 0.0;
      const std::string& column_name = header[c];
      if (!parseDouble(fields[c], v)) {
        throw InputError(path, where + ", column " + column_name,
                         "'" + fields[c] + "' is not a number");
      }
      if (!std::isfinite(v)) {
        throw InputError(path, where + ", column " + column_name,
                         "'" + fields[c] + "' is not a finite number");
      }
      if (c == 0) {
        t = v;
      } else {
        values[c - 1] = v;
      }
    }
    if (!first_row && !(t > previous_t)) {
      throw InputError(path, where + ", column time_s",
                       "time " + formatTime(t) + " s does not increase (previous " +
                           formatTime(previous_t) + " s)");
    }
    series.append(t, values);
    previous_t = t;
    first_row = false;
  }
  if (in.bad()) throw InputError(path, "file", "read error");
  return series;
}

void writeTextFileAtomically(const std::string& path, const std::string& contents) {
  AtomicFile file(path);
  file.write(contents);
  file.commit();
}

}  // namespace railcar
