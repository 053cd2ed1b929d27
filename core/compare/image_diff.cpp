#include "core/compare/image_diff.h"

#include <OpenColorIO/OpenColorIO.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "core/common/error.h"
#include "core/scene/scene.h"
#include "core/output/display_encoder.h"
#include "core/output/frame_image.h"

namespace skyrender {
namespace {

namespace OCIO = OCIO_NAMESPACE;

// An input file: its RGB pixel values as stored, and its display values (sRGB-encoded, [0, 1]).
struct LoadedImage {
  std::string kind;
  int width = 0, height = 0;
  std::vector<float> rgb;      // as stored (EXR: kcd m^-2)
  std::vector<float> display;  // sRGB-encoded
};

// The embedded OCIO config's default display and view: what `render` writes into PNGs unless a
// scene chooses otherwise.
const DisplayEncoder& default_display_encoder() {
  static const std::unique_ptr<DisplayEncoder> encoder = [] {
    std::istringstream in(embedded_ocio_config());
    const OCIO::ConstConfigRcPtr config = OCIO::Config::CreateFromStream(in);
    const std::string display = config->getDefaultDisplay();
    const std::string view = config->getDefaultView(display.c_str());
    return std::make_unique<DisplayEncoder>("", display, view);
  }();
  return *encoder;
}

void display_values_of_exr(const OIIO::ImageSpec& spec, LoadedImage& image) {
  const double to_cd_m2 = spec.get_float_attribute("skyrender:to_cd_m2", 1.0f);
  const double ev100 = spec.get_float_attribute("skyrender:exposure_ev100", static_cast<float>(ColourSettings{}.exposure_ev100));
  FrameImage frame(image.width, image.height);
  for (std::size_t i = 0; i < frame.pixels.size(); ++i)
    frame.pixels[i] = Rgb(static_cast<float>(image.rgb[3 * i] * to_cd_m2), static_cast<float>(image.rgb[3 * i + 1] * to_cd_m2),
                          static_cast<float>(image.rgb[3 * i + 2] * to_cd_m2));
  std::vector<std::uint8_t> rgb8;
  default_display_encoder().encode(frame, DisplayEncoder::exposure_scale_for_ev100(ev100), rgb8);
  image.display.resize(rgb8.size());
  for (std::size_t i = 0; i < rgb8.size(); ++i) image.display[i] = rgb8[i] / 255.0f;
}

// OIIO's errors may span lines (libpng's); a diagnostic is one line.
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (std::size_t pos = 0; (pos = text.find('\n', pos)) != std::string::npos;) text.replace(pos, 1, "; ");
  return text;
}

LoadedImage load(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such image file");
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError(path + ": cannot read image: " + one_line(OIIO::geterror()));
  const OIIO::ImageSpec spec = in->spec();
  LoadedImage image;
  const std::string format = in->format_name();
  if (format == "openexr") image.kind = "EXR";
  else if (format == "png") image.kind = "PNG";
  else throw InputError(path + ": expected an EXR or PNG image, found " + format);
  if (spec.nchannels < 3) throw InputError(path + ": expected an RGB image, found " + std::to_string(spec.nchannels) + " channel(s)");
  if (spec.depth != 1 || spec.width < 1 || spec.height < 1) throw InputError(path + ": expected a 2D image");
  image.width = spec.width;
  image.height = spec.height;
  image.rgb.resize(static_cast<std::size_t>(spec.width) * spec.height * 3);
  // Channels 0..2 only (an alpha channel takes no part).
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, image.rgb.data()))
    throw InputError(path + ": corrupt or truncated image: " + one_line(in->geterror()));
  in->close();
  if (image.kind == "EXR") display_values_of_exr(spec, image);
  else image.display = image.rgb;
  return image;
}

std::uint64_t count_nonfinite(const std::vector<float>& v) {
  std::uint64_t n = 0;
  for (const float x : v) n += std::isfinite(x) ? 0 : 1;
  return n;
}

OIIO::ImageBuf wrap(const LoadedImage& image) {
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::FLOAT);
  return OIIO::ImageBuf(spec, const_cast<float*>(image.rgb.data()));  // read-only use
}

void check_threshold(double value, const char* name, bool allow_negative) {
  if (!std::isfinite(value) || (!allow_negative && value < 0.0))
    throw InputError(std::string(name) + ": expected a finite number >= 0, found " + std::to_string(value));
}

}  // namespace

ImageDiff diff_images(const std::string& a_file, const std::string& b_file, const ImageDiffThresholds& t) {
  check_threshold(t.max_mean_de2000, "--max-mean-de2000", false);
  check_threshold(t.max_abs, "--max-abs", true);
  check_threshold(t.max_rel, "--max-rel", false);
  const LoadedImage a = load(a_file);
  const LoadedImage b = load(b_file);
  if (a.kind != b.kind)
    throw InputError(a_file + " is " + a.kind + " and " + b_file + " is " + b.kind + ": compare EXR with EXR, PNG with PNG");
  if (a.width != b.width || a.height != b.height)
    throw InputError(a_file + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " + b_file + " is " +
                     std::to_string(b.width) + "x" + std::to_string(b.height) + ": different sizes");

  ImageDiff d;
  d.kind = a.kind;
  d.width = a.width;
  d.height = a.height;
  d.nonfinite_a = count_nonfinite(a.rgb);
  d.nonfinite_b = count_nonfinite(b.rgb);

  // Numeric comparison. Without --max-abs nothing fails (infinite threshold), the figures stay.
  const float fail_abs = t.max_abs < 0.0 ? std::numeric_limits<float>::infinity() : static_cast<float>(t.max_abs);
  const float fail_rel = static_cast<float>(t.max_rel);
  const OIIO::ImageBufAlgo::CompareResults c = OIIO::ImageBufAlgo::compare(wrap(a), wrap(b), fail_abs, fail_abs, fail_rel, fail_rel);
  d.mean_abs = c.meanerror;
  d.rms = c.rms_error;
  d.psnr_db = c.PSNR;
  d.max_abs = c.maxerror;
  d.max_abs_x = c.maxx;
  d.max_abs_y = c.maxy;
  d.max_abs_channel = c.maxc;
  d.values_beyond = t.max_abs < 0.0 ? 0 : c.nfail;
  d.values_compared = static_cast<std::uint64_t>(a.rgb.size());

  // CIEDE2000 on display values.
  const std::size_t n = static_cast<std::size_t>(d.width) * d.height;
  d.de2000.resize(n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1024), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const Lab la = srgb_to_lab(a.display[3 * i], a.display[3 * i + 1], a.display[3 * i + 2]);
      const Lab lb = srgb_to_lab(b.display[3 * i], b.display[3 * i + 1], b.display[3 * i + 2]);
      d.de2000[i] = static_cast<float>(ciede2000(la, lb));
    }
  });
  d.de = delta_e_stats(d.de2000);
  d.de_max_x = static_cast<int>(d.de.max_index % static_cast<std::size_t>(d.width));
  d.de_max_y = static_cast<int>(d.de.max_index / static_cast<std::size_t>(d.width));
  return d;
}

std::vector<std::string> threshold_failures(const ImageDiff& d, const ImageDiffThresholds& t) {
  std::vector<std::string> why;
  char buf[160];
  if (!(d.de.mean <= t.max_mean_de2000)) {
    std::snprintf(buf, sizeof buf, "mean DE2000 %.4g > %.4g", d.de.mean, t.max_mean_de2000);
    why.emplace_back(buf);
  }
  if (t.max_abs >= 0.0 && d.values_beyond > 0) {
    std::snprintf(buf, sizeof buf, "%llu value(s) beyond abs %.4g and rel %.4g", static_cast<unsigned long long>(d.values_beyond), t.max_abs,
                  t.max_rel);
    why.emplace_back(buf);
  }
  if (d.nonfinite_a != d.nonfinite_b) {
    std::snprintf(buf, sizeof buf, "NaN/Inf values: %llu in A, %llu in B", static_cast<unsigned long long>(d.nonfinite_a),
                  static_cast<unsigned long long>(d.nonfinite_b));
    why.emplace_back(buf);
  }
  return why;
}

}  // namespace skyrender
