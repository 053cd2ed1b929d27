#include "core/measured/measured_sky.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <system_error>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/math_constants.h"
#include "core/common/text.h"
#include "core/scene/limits.h"

namespace skyrender {
namespace {

constexpr std::string_view kSunZenithKey = "sun_zenith_deg=";
constexpr const char* kRequired = "view_zenith_deg,view_azimuth_deg,Y";

// The ranges of the file's values (measured_sky.h).
constexpr double kMaxViewZenith_deg = 90.0;
constexpr double kMinViewAzimuth_deg = -360.0;
constexpr double kMaxViewAzimuth_deg = 720.0;

struct Field {
  std::string_view text;  // trimmed
  int column = 1;         // 1-based character position of the trimmed text in its line
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(line.find(',', start), line.size());
    std::string_view raw = line.substr(start, end - start);
    std::size_t lead = 0;
    while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t')) ++lead;
    fields.push_back({trim(raw), static_cast<int>(start + lead + 1)});
    if (end == line.size()) break;
    start = end + 1;
  }
  return fields;
}

std::optional<double> to_number(std::string_view t) {
  if (t.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return v;
}

// The accepted values of a number: [min, max], or > min when min_exclusive.
struct Range {
  double min = 0.0;
  double max = INFINITY;
  bool min_exclusive = false;
};

std::string describe(const Range& r) {
  if (std::isinf(r.max)) return std::string(r.min_exclusive ? "> " : ">= ") + format_number(r.min);
  return format_number(r.min) + ".." + format_number(r.max);
}

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(file_ + ": " + what); }
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line) + ": " + what);
  }
  [[noreturn]] void fail(int line, const Field& f, std::string_view key, const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line) + ":" + std::to_string(f.column) + ": " + std::string(key) + ": " + what);
  }

  double number(int line, const Field& f, std::string_view key, const Range& r) const {
    const std::optional<double> v = to_number(f.text);
    const std::string found = f.text.empty() ? "nothing" : "'" + std::string(f.text) + "'";
    const std::string expected = "expected a finite number " + describe(r);
    if (!v) fail(line, f, key, expected + ", found " + found);
    if (!std::isfinite(*v)) fail(line, f, key, expected + ", found " + found);
    const bool below = r.min_exclusive ? !(*v > r.min) : *v < r.min;
    if (below || *v > r.max) fail(line, f, key, expected + ", found " + found);
    return *v;
  }

 private:
  const std::string& file_;
};

// Where each column of interest is in the header (-1: absent).
struct Columns {
  int zenith = -1, azimuth = -1, luminance = -1, x = -1, y = -1, flags = -1;
  std::array<int, kSpectrumSamples> radiance{};
  bool spectrum = false;
};

std::string radiance_name(std::size_t i) { return "L" + std::to_string(static_cast<int>(wavelength_nm(i))); }

Columns read_header(const Reader& r, int line, const std::vector<Field>& fields) {
  Columns c;
  c.radiance.fill(-1);
  std::vector<std::string> names;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const Field& f = fields[i];
    const std::string name(f.text);
    if (name.empty()) r.fail(line, f, "header", "empty column name (expected " + std::string(kRequired) + " at least)");
    for (std::size_t j = 0; j < i; ++j)
      if (names[j] == name)
        r.fail(line, f, name, "the column is given twice (also at column " + std::to_string(fields[j].column) + ")");
    names.push_back(name);
    const int index = static_cast<int>(i);
    if (name == "view_zenith_deg") c.zenith = index;
    else if (name == "view_azimuth_deg") c.azimuth = index;
    else if (name == "Y") c.luminance = index;
    else if (name == "x") c.x = index;
    else if (name == "y") c.y = index;
    else if (name == "flags") c.flags = index;
    else
      for (std::size_t k = 0; k < kSpectrumSamples; ++k)
        if (name == radiance_name(k)) c.radiance[k] = index;
  }
  const auto require = [&](int index, const std::string& name, bool suggest) {
    if (index >= 0) return;
    std::string what = "the header has no column '" + name + "' (expected " + kRequired + " at least";
    if (suggest) {
      std::vector<std::string> unknown;
      for (const auto& n : names)
        if (n != "view_zenith_deg" && n != "view_azimuth_deg") unknown.push_back(n);
      if (const std::string near = nearest_name(name, unknown); !near.empty()) what += "; did you mean '" + near + "'?";
    }
    r.fail(line, what + ")");
  };
  require(c.zenith, "view_zenith_deg", true);
  require(c.azimuth, "view_azimuth_deg", true);
  require(c.luminance, "Y", false);
  if ((c.x >= 0) != (c.y >= 0))
    r.fail(line, std::string("the header has column '") + (c.x >= 0 ? "x" : "y") + "' without '" + (c.x >= 0 ? "y" : "x") +
                     "' (chromaticity needs both)");
  const auto present = std::count_if(c.radiance.begin(), c.radiance.end(), [](int i) { return i >= 0; });
  if (present > 0 && present < static_cast<long>(kSpectrumSamples)) {
    std::size_t first_present = 0, first_missing = 0;
    while (c.radiance[first_present] < 0) ++first_present;
    while (c.radiance[first_missing] >= 0) ++first_missing;
    r.fail(line, "the header has column '" + radiance_name(first_present) + "' but not '" + radiance_name(first_missing) +
                     "': the spectrum needs all " + std::to_string(kSpectrumSamples) + " columns " + radiance_name(0) + ".." +
                     radiance_name(kSpectrumSamples - 1) + " or none");
  }
  c.spectrum = present > 0;
  return c;
}

// `sun_zenith_deg=` where it starts a word of a comment line; npos otherwise.
std::size_t find_sun_zenith(std::string_view line) {
  for (std::size_t pos = line.find(kSunZenithKey); pos != std::string_view::npos; pos = line.find(kSunZenithKey, pos + 1)) {
    const char before = pos == 0 ? ' ' : line[pos - 1];
    if (!(std::isalnum(static_cast<unsigned char>(before)) || before == '_')) return pos;
  }
  return std::string_view::npos;
}

}  // namespace

double sun_distance_deg(double view_zenith_deg, double view_azimuth_deg, double sun_zenith_deg) {
  const double z = view_zenith_deg * kDegToRad, a = view_azimuth_deg * kDegToRad, s = sun_zenith_deg * kDegToRad;
  const double c = std::cos(z) * std::cos(s) + std::sin(z) * std::sin(s) * std::cos(a);
  return std::acos(std::clamp(c, -1.0, 1.0)) / kDegToRad;
}

MeasuredSky parse_measured_sky(std::string_view text, const std::string& file) {
  const Reader r(file);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a UTF-8 byte-order mark
  if (trim(text).find_first_not_of("\n\r \t") == std::string_view::npos)
    r.fail(std::string("empty file (expected comments with sun_zenith_deg=NUMBER, then the header ") + kRequired + ",...)");

  MeasuredSky sky;
  sky.file = file;
  std::optional<double> sun_zenith_deg;
  int sun_zenith_line = 0;
  std::optional<Columns> columns;
  std::size_t header_fields = 0;
  int header_line = 0;
  int line_no = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!line.empty() && line[0] == '#') {
      const std::size_t key = find_sun_zenith(line);
      if (key == std::string_view::npos) continue;
      const std::size_t value_start = key + kSunZenithKey.size();
      std::size_t value_end = value_start;
      while (value_end < line.size() && line[value_end] != ' ' && line[value_end] != '\t' && line[value_end] != ',' &&
             line[value_end] != ';')
        ++value_end;
      const Field f{line.substr(value_start, value_end - value_start), static_cast<int>(value_start + 1)};
      if (sun_zenith_deg)
        r.fail(line_no, f, "sun_zenith_deg", "given twice (also on line " + std::to_string(sun_zenith_line) + ")");
      sun_zenith_deg = r.number(line_no, f, "sun_zenith_deg", {kMinSunZenith_deg, kMaxSunZenith_deg});
      sun_zenith_line = line_no;
      continue;
    }
    if (trim(line).empty()) continue;
    const std::vector<Field> fields = split_fields(line);
    if (!columns) {
      columns = read_header(r, line_no, fields);
      header_fields = fields.size();
      header_line = line_no;
      continue;
    }
    if (fields.size() != header_fields)
      r.fail(line_no, "expected " + std::to_string(header_fields) + " fields as in the header (line " + std::to_string(header_line) +
                          "), found " + std::to_string(fields.size()));
    const Columns& c = *columns;
    if (c.flags >= 0 && !fields[c.flags].text.empty()) {
      sky.flagged.push_back({line_no, std::string(fields[c.flags].text)});
      continue;
    }
    MeasuredSample s;
    s.line = line_no;
    s.view_zenith_deg = r.number(line_no, fields[c.zenith], "view_zenith_deg", {0.0, kMaxViewZenith_deg});
    s.view_azimuth_deg = r.number(line_no, fields[c.azimuth], "view_azimuth_deg", {kMinViewAzimuth_deg, kMaxViewAzimuth_deg});
    s.Y_cd_m2 = r.number(line_no, fields[c.luminance], "Y", {0.0, INFINITY, true});
    if (c.x >= 0) s.xy = Chromaticity{r.number(line_no, fields[c.x], "x", {0.0, 1.0}), r.number(line_no, fields[c.y], "y", {0.0, 1.0})};
    if (c.spectrum) {
      Spectrum L;
      for (std::size_t k = 0; k < kSpectrumSamples; ++k) L[k] = r.number(line_no, fields[c.radiance[k]], radiance_name(k), {0.0});
      s.radiance = L;
    }
    sky.samples.push_back(s);
  }
  if (!columns) r.fail(std::string("no header line (only comments; expected ") + kRequired + " at least)");
  if (!sun_zenith_deg) r.fail("no 'sun_zenith_deg=NUMBER' in the header comments (the sun's zenith angle at the observer, degrees)");
  if (sky.samples.empty()) {
    if (!sky.flagged.empty())
      r.fail("no usable rows: all " + std::to_string(sky.flagged.size()) + " rows are flagged (column 'flags')");
    r.fail("no usable rows: the header (line " + std::to_string(header_line) + ") is followed by no samples");
  }
  sky.sun_zenith_deg = *sun_zenith_deg;
  sky.has_chromaticity = columns->x >= 0;
  sky.has_spectrum = columns->spectrum;
  for (MeasuredSample& s : sky.samples) s.sun_distance_deg = sun_distance_deg(s.view_zenith_deg, s.view_azimuth_deg, sky.sun_zenith_deg);
  return sky;
}

MeasuredSky read_measured_sky(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError(file + ": is a folder, not a measured sky file");
  return parse_measured_sky(read_file(file), file);
}

MeasuredSky without_sun_neighbourhood(const MeasuredSky& sky, double exclude_deg) {
  if (!std::isfinite(exclude_deg) || exclude_deg < 0.0 || exclude_deg > 180.0)
    throw InputError("sun exclusion angle " + format_number(exclude_deg) + " deg: expected 0..180");
  MeasuredSky kept = sky;
  kept.samples.clear();
  for (const MeasuredSample& s : sky.samples)
    if (!(s.sun_distance_deg < exclude_deg)) kept.samples.push_back(s);
  if (kept.samples.empty())
    throw InputError(sky.file + ": no samples left after leaving out the " + std::to_string(sky.samples.size()) + " within " +
                     format_number(exclude_deg) + " deg of the sun");
  return kept;
}

}  // namespace skyrender
