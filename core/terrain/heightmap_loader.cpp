// load_heightmap: a heightmap (and optional albedo texture) from image files through OIIO.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <OpenImageIO/imageio.h>

#include "core/common/error.h"
#include "core/terrain/heightfield.h"

namespace skyrender {
namespace {

constexpr int kMinSide = 2;      // a grid needs at least one cell
constexpr int kMaxSide = 32768;  // keeps vertex indices in 32 bits and the scene within memory

// One line: OIIO's error texts may span several (a diagnostic is one line, docs/spec/cli.md).
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (char& c : text)
    if (c == '\n') c = ';';
  return text;
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw InputError(file + ": " + one_line(what));
}

// libpng prints "libpng error: ..." to stderr itself before OIIO reports the same error; while a
// heightmap is decoded (set-up, one thread) stderr is pointed at /dev/null so that the user sees
// the one-line InputError only.
class QuietStderr {
 public:
  QuietStderr() {
    std::fflush(stderr);
    saved_ = ::dup(STDERR_FILENO);
    const int null_fd = ::open("/dev/null", O_WRONLY);
    if (saved_ >= 0 && null_fd >= 0) ::dup2(null_fd, STDERR_FILENO);
    if (null_fd >= 0) ::close(null_fd);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      ::dup2(saved_, STDERR_FILENO);
      ::close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_ = -1;
};

// A decoded image: nchannels floats per pixel, row 0 the top row. Integer formats are read
// normalised to [0, 1] (OIIO divides by the type's maximum, 65535 for 16-bit).
struct Image {
  int width = 0, height = 0, nchannels = 0;
  OIIO::TypeDesc format;
  std::vector<float> pixels;
};

Image read_image(const std::string& file, const char* role) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail(file, std::string("no such ") + role + " file");
  auto in = OIIO::ImageInput::open(file);
  if (!in) fail(file, std::string("cannot read the ") + role + " image (" + OIIO::geterror() + ")");
  const OIIO::ImageSpec& spec = in->spec();
  Image img;
  img.width = spec.width;
  img.height = spec.height;
  img.nchannels = spec.nchannels;
  img.format = spec.format;
  if (spec.depth > 1) fail(file, std::string("expected a 2D ") + role + " image, got a volume");
  if (img.width < kMinSide || img.height < kMinSide)
    fail(file, std::string("expected a ") + role + " image of at least 2x2 texels, got " +
                   std::to_string(img.width) + "x" + std::to_string(img.height));
  if (img.width > kMaxSide || img.height > kMaxSide)
    fail(file, std::string("expected a ") + role + " image of at most 32768 texels a side, got " +
                   std::to_string(img.width) + "x" + std::to_string(img.height));
  img.pixels.resize(std::size_t(img.width) * img.height * img.nchannels);
  bool decoded = false;
  {
    const QuietStderr quiet;
    decoded = in->read_image(0, 0, 0, img.nchannels, OIIO::TypeDesc::FLOAT, img.pixels.data());
  }
  if (!decoded)
    fail(file, std::string("cannot decode the ") + role + " image (" + in->geterror() + ")");
  return img;
}

// sRGB decoding (IEC 61966-2-1): linear = c / 12.92 for c <= 0.04045, else ((c + 0.055) / 1.055)^2.4.
float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : float(std::pow((double(c) + 0.055) / 1.055, 2.4));
}

void check_settings(const HeightmapSettings& s) {
  if (!(s.metres_per_texel > 0.0) || !std::isfinite(s.metres_per_texel))
    fail(s.file, "expected metres_per_texel > 0, got " + std::to_string(s.metres_per_texel));
  if (!std::isfinite(s.height_scale_m)) fail(s.file, "expected a finite height_scale_m");
  if (!std::isfinite(s.height_offset_m)) fail(s.file, "expected a finite height_offset_m");
}

// The albedo texture resampled bilinearly to the grid: texel centres span the same extent as the
// heightmap samples (corner to corner), north up in both.
std::vector<Rgb> load_albedo(const std::string& file, int width, int height) {
  const Image img = read_image(file, "albedo");
  if (img.nchannels != 1 && img.nchannels != 3 && img.nchannels != 4)
    fail(file, "expected an albedo image with 1, 3 or 4 channels, got " + std::to_string(img.nchannels));
  const bool srgb_encoded = img.format.basetype != OIIO::TypeDesc::FLOAT &&
                            img.format.basetype != OIIO::TypeDesc::HALF &&
                            img.format.basetype != OIIO::TypeDesc::DOUBLE;
  std::vector<Rgb> texels(std::size_t(img.width) * img.height);
  for (std::size_t k = 0; k < texels.size(); ++k) {
    const float* p = &img.pixels[k * img.nchannels];
    Rgb c = img.nchannels == 1 ? Rgb(p[0]) : Rgb(p[0], p[1], p[2]);
    if (!is_finite(c)) fail(file, "NaN or infinite albedo at texel " + std::to_string(k % img.width) + "," + std::to_string(k / img.width));
    if (srgb_encoded) c = {srgb_to_linear(c.r), srgb_to_linear(c.g), srgb_to_linear(c.b)};
    texels[k] = {std::clamp(c.r, 0.0f, 1.0f), std::clamp(c.g, 0.0f, 1.0f), std::clamp(c.b, 0.0f, 1.0f)};
  }
  std::vector<Rgb> albedo(std::size_t(width) * height);
  for (int j = 0; j < height; ++j) {
    // Grid row j (y north) is image row height-1-j scaled to the texture's rows.
    const double v = double(height - 1 - j) / (height - 1) * (img.height - 1);
    const int r0 = std::min(int(v), img.height - 2);
    const float fy = float(v - r0);
    for (int i = 0; i < width; ++i) {
      const double u = double(i) / (width - 1) * (img.width - 1);
      const int c0 = std::min(int(u), img.width - 2);
      const float fx = float(u - c0);
      const auto t = [&](int c, int r) { return texels[std::size_t(r) * img.width + c]; };
      albedo[std::size_t(j) * width + i] =
          (t(c0, r0) * (1 - fx) + t(c0 + 1, r0) * fx) * (1 - fy) + (t(c0, r0 + 1) * (1 - fx) + t(c0 + 1, r0 + 1) * fx) * fy;
    }
  }
  return albedo;
}

}  // namespace

Heightfield load_heightmap(const HeightmapSettings& settings) {
  check_settings(settings);
  const std::string& file = settings.file;
  if (file.empty()) throw InputError("heightmap: no file given");
  const Image img = read_image(file, "heightmap");
  if (img.nchannels != 1)
    fail(file, "expected a single-channel heightmap, got " + std::to_string(img.nchannels) + " channels");
  const auto base = img.format.basetype;
  const bool is_float = base == OIIO::TypeDesc::FLOAT || base == OIIO::TypeDesc::HALF || base == OIIO::TypeDesc::DOUBLE;
  if (!is_float && base != OIIO::TypeDesc::UINT16)
    fail(file, std::string("expected a 16-bit integer or floating-point heightmap, got ") + img.format.c_str());

  Heightfield hf;
  hf.width = img.width;
  hf.height = img.height;
  hf.spacing_m = settings.metres_per_texel;
  hf.height_m.resize(img.pixels.size());
  for (int j = 0; j < hf.height; ++j) {
    const int row = hf.height - 1 - j;  // the top image row is the north edge (largest y)
    for (int i = 0; i < hf.width; ++i) {
      // 16-bit: OIIO already read v = stored / 65535, so both cases are h = v * scale + offset.
      const float v = img.pixels[std::size_t(row) * img.width + i];
      const double h_m = double(v) * settings.height_scale_m + settings.height_offset_m;
      if (!std::isfinite(v) || !std::isfinite(float(h_m)))
        fail(file, "NaN or infinite height at texel " + std::to_string(i) + "," + std::to_string(row));
      hf.height_m[std::size_t(j) * hf.width + i] = float(h_m);
    }
  }
  if (!settings.albedo_file.empty()) hf.albedo = load_albedo(settings.albedo_file, hf.width, hf.height);
  hf.cache_gradients();
  hf.cache_shading();
  return hf;
}

}  // namespace skyrender
