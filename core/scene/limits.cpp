#include "core/scene/limits.h"

#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/common/text.h"

namespace skyrender {
namespace {

// Whole numbers "A<sep>B" with nothing else around them.
bool parse_pair(std::string_view text, char sep, int& a, int& b) {
  const auto pos = text.find(sep);
  if (pos == std::string_view::npos || pos == 0 || pos + 1 == text.size()) return false;
  try {
    const std::string s(text);
    std::size_t n1 = 0, n2 = 0;
    a = std::stoi(s.substr(0, pos), &n1);
    b = std::stoi(s.substr(pos + 1), &n2);
    return n1 == pos && n2 == s.size() - pos - 1;
  } catch (...) {
    return false;
  }
}

std::string range_text(double min, double max) { return format_number(min) + ".." + format_number(max); }

}  // namespace

std::optional<std::string> frame_size_problem(long width_px, long height_px) {
  if (width_px * height_px <= kMaxFramePixels) return std::nullopt;
  return "a " + std::to_string(width_px) + "x" + std::to_string(height_px) + " frame exceeds the limit of " + std::to_string(kMaxFramePixels) +
         " pixels";
}

std::optional<std::string> add_image_format(std::string_view name, ImageFormats& formats) {
  if (name == "exr") formats.exr = true;
  else if (name == "png") formats.png = true;
  else return "expected exr or png, found '" + std::string(name) + "'";
  return std::nullopt;
}

std::optional<std::string> add_aov(std::string_view name, AovSet& aovs) {
  bool* flag = nullptr;
  if (name == "depth") flag = &aovs.depth;
  else if (name == "transmittance") flag = &aovs.transmittance;
  else if (name == "inscatter") flag = &aovs.inscatter;
  else if (name == "object") flag = &aovs.object;
  else if (name == "hit") flag = &aovs.hit;
  else if (name == "all") {
    if (aovs.any()) return std::string("'all' with other layers listed: each layer once");
    aovs = AovSet{true, true, true, true, true};
    return std::nullopt;
  } else {
    return "'" + std::string(name) + "' is not an AOV; expected " + kAovNames;
  }
  if (*flag) return "'" + std::string(name) + "' listed twice";
  *flag = true;
  return std::nullopt;
}

std::optional<std::string> frame_range_problem(int first, int last, int frame_count) {
  if (first < 0 || last <= first) return "expected A:B with 0 <= A < B (frames A to B-1)";
  if (first >= frame_count)
    return "frame " + std::to_string(first) + " is beyond the sequence, which has " + std::to_string(frame_count) + " frame(s) (0 to " +
           std::to_string(frame_count - 1) + ")";
  return std::nullopt;
}

void check_option_range(std::string_view option, double value, double min, double max, std::string_view why) {
  if (std::isfinite(value) && value >= min && value <= max) return;
  throw InputError(std::string(option) + " " + format_number(value) + ": expected " + range_text(min, max) +
                   (why.empty() ? "" : " (" + std::string(why) + ")"));
}

void check_option_range(std::string_view option, int value, int min, int max, std::string_view why) {
  if (value >= min && value <= max) return;
  throw InputError(std::string(option) + " " + std::to_string(value) + ": expected " + std::to_string(min) + ".." + std::to_string(max) +
                   (why.empty() ? "" : " (" + std::string(why) + ")"));
}

ImageFormats parse_formats_option(std::string_view text) {
  const auto fail = [&](const std::string& what) {
    throw InputError("--formats " + std::string(text) + ": " + what + "; expected exr,png, exr, png or none");
  };
  ImageFormats formats;
  if (text == "none") return formats;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view name = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (name == "none") fail("none cannot be combined with a format");
    const ImageFormats before = formats;
    if (add_image_format(name, formats)) fail("'" + std::string(name) + "' is not a format");
    if (before.exr == formats.exr && before.png == formats.png) fail("'" + std::string(name) + "' listed twice");
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return formats;
}

AovSet parse_aovs_option(std::string_view text) {
  AovSet aovs;
  if (text == "none") return aovs;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view name = text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (name == "none") throw InputError("--aovs " + std::string(text) + ": none cannot be combined with a layer");
    if (const auto why = add_aov(name, aovs)) throw InputError("--aovs " + std::string(text) + ": " + *why + " (comma-separated, or none)");
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return aovs;
}

std::pair<int, int> parse_frames_option(std::string_view text) {
  int a = 0, b = 0;
  if (!parse_pair(text, ':', a, b) || a < 0 || b <= a)
    throw InputError("--frames " + std::string(text) + ": expected A:B with 0 <= A < B (frames A to B-1)");
  return {a, b};
}

std::pair<int, int> parse_shard_option(std::string_view text) {
  int i = 0, n = 0;
  if (!parse_pair(text, '/', i, n) || n < 1 || i < 0 || i >= n) throw InputError("--shard " + std::string(text) + ": expected I/N with 0 <= I < N");
  return {i, n};
}

}  // namespace skyrender
