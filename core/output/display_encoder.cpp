#include "core/output/display_encoder.h"

#include <OpenColorIO/OpenColorIO.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "core/common/error.h"
#include "core/output/display_table_lanes.h"

namespace OCIO = OCIO_NAMESPACE;

namespace skyrender {

namespace {

std::uint32_t float_bits(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, 4);
  return b;
}
float bits_float(std::uint32_t b) {
  float x;
  std::memcpy(&x, &b, 4);
  return x;
}
std::uint8_t to_code(float v) {
  // NaN-safe clamp (a NaN becomes 0), then round to nearest.
  const float clamped = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
  return static_cast<std::uint8_t>(clamped * 255.0f + 0.5f);
}

// The table's shaper: the bit pattern of x + 2^kLog2Min, scaled so that a node falls on every
// quarter octave (the float's exponent and its two top mantissa bits): a piecewise-linear log2 of
// x whose kinks are all on nodes, so that within a cell each axis is linear in x.
struct Shaper {
  static constexpr int kN = DisplayEncoder::kTableSize;
  static constexpr std::uint32_t kNodeStep = (1u << 23) / DisplayEncoder::kNodesPerOctave;
  std::uint32_t b0 = float_bits(DisplayEncoder::kTableMin);
  float offset = DisplayEncoder::kTableMin;
  static constexpr float kToU = 1.0f / kNodeStep;  // a power of two: exact
  // x in [0, kTableMax] (the caller checks).
  float u(float x) const { return static_cast<float>(float_bits(x + offset) - b0) * kToU; }
  float node(int i) const { return bits_float(b0 + static_cast<std::uint32_t>(i) * kNodeStep) - offset; }
  float node_between(int i) const { return bits_float(b0 + static_cast<std::uint32_t>(i) * kNodeStep + kNodeStep / 2) - offset; }
};

}  // namespace

struct DisplayEncoder::Impl {
  OCIO::ConstConfigRcPtr config;
  OCIO::ConstCPUProcessorRcPtr cpu;
  Shaper shaper;
  std::vector<float> table;  // [r][g][b][4] of shaped outputs (R, G, B, 0); empty: the exact path only
  // The output shaper: the table holds out_shape(clamp(OCIO value, 0, 1)), interpolated, then
  // turned into the 8-bit code by `codes` (65536 steps of the shaped value). The sRGB decoding
  // makes an sRGB-encoded display's values linear-light, where the ACES output transform's
  // gamut clips are straight (interpolated in code values they bend by up to 9 codes at a
  // saturated green's red channel); the identity suits linear displays. Both are checked and the
  // closer one kept.
  enum class OutShape { kIdentity, kSrgbDecode } out_shape = OutShape::kIdentity;
  std::vector<std::uint8_t> codes;  // [65536]
  double check_error = 0.0;
  std::vector<std::uint8_t> exact_cell;  // [(N-1)^3]: 1 where the cell takes the exact path
  double exact_fraction = 0.0;
  DisplayTableView view;  // the above, for the eight-lane look-up

  static float shape(OutShape o, float v) {
    const float c = v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
    if (o == OutShape::kIdentity) return c;
    return c <= 0.04045f ? c / 12.92f : static_cast<float>(std::pow((c + 0.055) / 1.055, 2.4));
  }
  static float unshape(OutShape o, float s) {
    if (o == OutShape::kIdentity) return s;
    return s <= 0.0031308f ? s * 12.92f : static_cast<float>(1.055 * std::pow(static_cast<double>(s), 1.0 / 2.4) - 0.055);
  }
  static constexpr float kCodeSteps = 65535.0f;
  static constexpr float kCellTolerance_codes = 0.5f;
  std::uint8_t code_of(float shaped) const {
    const float c = shaped > 0.0f ? (shaped < 1.0f ? shaped : 1.0f) : 0.0f;
    return codes[static_cast<std::size_t>(c * kCodeSteps + 0.5f)];
  }

  bool in_table(float r, float g, float b) const {
    // Written so that a NaN fails.
    return r >= 0.0f && g >= 0.0f && b >= 0.0f && r <= kTableMax && g <= kTableMax && b <= kTableMax;
  }
  // Tetrahedral interpolation of the table at display-linear (r, g, b), all in the table's domain;
  // false (and nothing written) when the cell is one that takes the exact path.
  bool lookup(float r, float g, float b, float* out) const {
    constexpr int N = kTableSize;
    const float ur = shaper.u(r), ug = shaper.u(g), ub = shaper.u(b);
    const int ir = std::min(static_cast<int>(ur), N - 2), ig = std::min(static_cast<int>(ug), N - 2), ib = std::min(static_cast<int>(ub), N - 2);
    const std::size_t cell = (static_cast<std::size_t>(ir) * (N - 1) + ig) * (N - 1) + ib;
    if (exact_cell[cell]) return false;
    interpolate(ir, ig, ib, ur - ir, ug - ig, ub - ib, out);
    return true;
  }
  void interpolate(int ir, int ig, int ib, float fr, float fg, float fb, float* out) const {
    constexpr int N = kTableSize;
    constexpr int sr = N * N * 4, sg = N * 4, sb = 4;
    const float* c000 = &table[static_cast<std::size_t>(ir) * sr + ig * sg + ib * sb];
    const float* c111 = c000 + sr + sg + sb;
    const float *c1, *c2;
    float w0, w1, w2, w3;  // weights of c000, c1, c2, c111
    if (fr >= fg) {
      if (fg >= fb) {  // r >= g >= b
        c1 = c000 + sr, c2 = c000 + sr + sg, w0 = 1 - fr, w1 = fr - fg, w2 = fg - fb, w3 = fb;
      } else if (fr >= fb) {  // r >= b > g
        c1 = c000 + sr, c2 = c000 + sr + sb, w0 = 1 - fr, w1 = fr - fb, w2 = fb - fg, w3 = fg;
      } else {  // b > r >= g
        c1 = c000 + sb, c2 = c000 + sr + sb, w0 = 1 - fb, w1 = fb - fr, w2 = fr - fg, w3 = fg;
      }
    } else {
      if (fb >= fg) {  // b >= g > r
        c1 = c000 + sb, c2 = c000 + sg + sb, w0 = 1 - fb, w1 = fb - fg, w2 = fg - fr, w3 = fr;
      } else if (fb >= fr) {  // g > b >= r
        c1 = c000 + sg, c2 = c000 + sg + sb, w0 = 1 - fg, w1 = fg - fb, w2 = fb - fr, w3 = fr;
      } else {  // g > r > b
        c1 = c000 + sg, c2 = c000 + sr + sg, w0 = 1 - fg, w1 = fg - fr, w2 = fr - fb, w3 = fb;
      }
    }
    for (int k = 0; k < 3; ++k) out[k] = w0 * c000[k] + w1 * c1[k] + w2 * c2[k] + w3 * c111[k];
  }

  void fill_table(OutShape o, const std::vector<float>& raw) {
    out_shape = o;
    // Four floats a node (the fourth 0): one aligned 16-byte load a corner for the lanes.
    table.assign(raw.size() / 3 * 4, 0.0f);
    for (std::size_t i = 0; i < raw.size(); ++i) table[i / 3 * 4 + i % 3] = shape(o, raw[i]);
    codes.resize(65536);
    for (std::size_t i = 0; i < codes.size(); ++i) codes[i] = to_code(unshape(o, static_cast<float>(i) / kCodeSteps));
  }

  void build_table() {
    constexpr int N = kTableSize, C = N - 1;
    std::vector<float> nodes(N);
    for (int i = 0; i < N; ++i) nodes[i] = shaper.node(i);
    // OCIO at the nodes, and at the centre of every cell (in the shaper's coordinates).
    std::vector<float> raw(static_cast<std::size_t>(N) * N * N * 3), centre(static_cast<std::size_t>(C) * C * C * 3);
    const auto mid = [&](int i) { return shaper.node_between(i); };
    tbb::parallel_for(0, N, [&](int ir) {
      float* row = &raw[static_cast<std::size_t>(ir) * N * N * 3];
      for (int ig = 0; ig < N; ++ig)
        for (int ib = 0; ib < N; ++ib) {
          float* v = row + (static_cast<std::size_t>(ig) * N + ib) * 3;
          v[0] = nodes[ir], v[1] = nodes[ig], v[2] = nodes[ib];
        }
      OCIO::PackedImageDesc desc(row, N * N, 1, 3);
      cpu->apply(desc);
      if (ir == C) return;
      float* crow = &centre[static_cast<std::size_t>(ir) * C * C * 3];
      for (int ig = 0; ig < C; ++ig)
        for (int ib = 0; ib < C; ++ib) {
          float* v = crow + (static_cast<std::size_t>(ig) * C + ib) * 3;
          v[0] = mid(ir), v[1] = mid(ig), v[2] = mid(ib);
        }
      OCIO::PackedImageDesc cdesc(crow, C * C, 1, 3);
      cpu->apply(cdesc);
    });
    // Each output shape: the cells whose centre misses OCIO's code by more than half a code take
    // the exact path; the shape with fewer of them is kept.
    std::vector<std::uint8_t> flags(static_cast<std::size_t>(C) * C * C);
    std::size_t best = flags.size() + 1;
    OutShape best_shape = OutShape::kIdentity;
    for (const OutShape o : {OutShape::kSrgbDecode, OutShape::kIdentity}) {
      fill_table(o, raw);
      std::size_t count = 0;
      for (std::size_t cell = 0; cell < flags.size(); ++cell) {
        const int ir = static_cast<int>(cell / (C * C)), ig = static_cast<int>(cell / C % C), ib = static_cast<int>(cell % C);
        float v[3];
        interpolate(ir, ig, ib, 0.5f, 0.5f, 0.5f, v);
        bool bad = false;
        for (int k = 0; k < 3; ++k) {
          const float e = centre[3 * cell + k];
          const float exact_code = 255.0f * (e > 0.0f ? (e < 1.0f ? e : 1.0f) : 0.0f);
          bad = bad || std::abs(255.0f * unshape(o, v[k]) - exact_code) > kCellTolerance_codes;
        }
        flags[cell] = bad;
        count += bad;
      }
      if (count < best) best = count, best_shape = o, exact_cell = flags;
    }
    fill_table(best_shape, raw);
    exact_fraction = static_cast<double>(best) / flags.size();
    exact_cell.resize(flags.size() + 3, 0);  // 3 bytes of padding: the lanes gather 32 bits at a byte
    view.table = table.data();
    view.exact_cell = exact_cell.data();
    view.codes = codes.data();
    view.shaper_b0 = shaper.b0;
    view.shaper_offset = shaper.offset;
    view.shaper_to_u = Shaper::kToU;
    view.size = kTableSize;
    view.domain_max = kTableMax;
    // The check: points anywhere in the cells (a fixed pseudo-random sequence), the table's codes
    // against OCIO's where the table answers.
    constexpr int kChecks = 32768;
    std::vector<float> exact(static_cast<std::size_t>(kChecks) * 3);
    std::uint64_t state = 0x9E3779B97F4A7C15ull;
    const auto next_u = [&] {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      return static_cast<double>(state >> 11) / 9007199254740992.0 * (N - 1);
    };
    for (int i = 0; i < kChecks; ++i)
      for (int k = 0; k < 3; ++k) {
        const double u = next_u();
        const int j = std::min(static_cast<int>(u), N - 2);
        exact[3 * i + k] = nodes[j] + static_cast<float>(u - j) * (nodes[j + 1] - nodes[j]);
      }
    const std::vector<float> points = exact;
    OCIO::PackedImageDesc desc(exact.data(), kChecks, 1, 3);
    cpu->apply(desc);
    int worst = 0;
    for (int i = 0; i < kChecks; ++i) {
      float v[3];
      if (!lookup(points[3 * i], points[3 * i + 1], points[3 * i + 2], v)) continue;
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(int(code_of(v[k])) - int(to_code(exact[3 * i + k]))));
    }
    check_error = worst;
    if (worst > kMaxTableCodeError) table.clear();
  }
};

DisplayEncoder::DisplayEncoder(const std::string& config_file, const std::string& display, const std::string& view)
    : impl_(std::make_unique<Impl>()) {
  const std::string name = config_file.empty() ? "the embedded OCIO config (configs/ocio/config.ocio)" : config_file;
  try {
    if (config_file.empty()) {
      std::istringstream in(embedded_ocio_config());
      impl_->config = OCIO::Config::CreateFromStream(in);
    } else {
      impl_->config = OCIO::Config::CreateFromFile(config_file.c_str());
    }
    impl_->config->validate();
  } catch (const OCIO::Exception& e) {
    throw InputError(name + ": not a valid OCIO config: " + e.what());
  }
  const auto& cfg = impl_->config;
  bool display_found = false;
  std::string displays;
  for (int i = 0; i < cfg->getNumDisplays(); ++i) {
    displays += (displays.empty() ? "" : ", ") + std::string(cfg->getDisplay(i));
    display_found = display_found || display == cfg->getDisplay(i);
  }
  if (!display_found) throw InputError(name + ": colour.display '" + display + "' is not a display (displays: " + displays + ")");
  bool view_found = false;
  std::string views;
  for (int i = 0; i < cfg->getNumViews(display.c_str()); ++i) {
    views += (views.empty() ? "" : ", ") + std::string(cfg->getView(display.c_str(), i));
    view_found = view_found || view == cfg->getView(display.c_str(), i);
  }
  if (!view_found) throw InputError(name + ": colour.view '" + view + "' is not a view of display '" + display + "' (views: " + views + ")");
  try {
    auto t = OCIO::DisplayViewTransform::Create();
    t->setSrc(OCIO::ROLE_SCENE_LINEAR);
    t->setDisplay(display.c_str());
    t->setView(view.c_str());
    impl_->cpu = cfg->getProcessor(t)->getDefaultCPUProcessor();
  } catch (const OCIO::Exception& e) {
    throw InputError(name + ": cannot build the display transform for " + display + " / " + view + ": " + e.what());
  }
  impl_->build_table();
}

bool DisplayEncoder::uses_table() const { return !impl_->table.empty(); }
double DisplayEncoder::table_check_max_code_error() const { return impl_->check_error; }
double DisplayEncoder::table_exact_cell_fraction() const { return impl_->exact_fraction; }

DisplayEncoder::~DisplayEncoder() = default;

double DisplayEncoder::exposure_scale_for_ev100(double ev100) { return 1.0 / (1.2 * std::exp2(ev100)); }

void DisplayEncoder::encode(const FrameImage& image, double exposure_scale, std::vector<std::uint8_t>& rgb8) const {
  encode_table(image, exposure_scale, rgb8, display_table_lanes_available());
}

void DisplayEncoder::encode_one_at_a_time(const FrameImage& image, double exposure_scale, std::vector<std::uint8_t>& rgb8) const {
  encode_table(image, exposure_scale, rgb8, false);
}

void DisplayEncoder::encode_table(const FrameImage& image, double exposure_scale, std::vector<std::uint8_t>& rgb8, bool lanes) const {
  if (!uses_table()) return encode_exact(image, exposure_scale, rgb8);
  rgb8.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  const float scale = static_cast<float>(exposure_scale);
  tbb::parallel_for(tbb::blocked_range<int>(0, image.height, 16), [&](const tbb::blocked_range<int>& rows) {
    std::vector<float> outside;     // the row's pixels outside the table, through OCIO
    std::vector<int> outside_x;
    for (int y = rows.begin(); y < rows.end(); ++y) {
      std::uint8_t* out = &rgb8[static_cast<std::size_t>(y) * image.width * 3];
      const Rgb* row = &image.pixels[static_cast<std::size_t>(y) * image.width];
      outside.clear(), outside_x.clear();
      // One pixel: the table, or OCIO with the row's other pixels outside the table.
      const auto one = [&](int x) {
        const Rgb& c = row[x];
        const float r = c.r * scale, g = c.g * scale, b = c.b * scale;
        float v[3];
        if (!impl_->in_table(r, g, b) || !impl_->lookup(r, g, b, v)) {
          outside.insert(outside.end(), {r, g, b});
          outside_x.push_back(x);
          return;
        }
        out[3 * x + 0] = impl_->code_of(v[0]), out[3 * x + 1] = impl_->code_of(v[1]), out[3 * x + 2] = impl_->code_of(v[2]);
      };
      int x = 0;
      if (lanes) {
        for (; x + 8 <= image.width; x += 8)
          for (std::uint32_t left = display_table_lookup8(impl_->view, row + x, scale, out + 3 * x); left != 0; left &= left - 1)
            one(x + __builtin_ctz(left));
      }
      for (; x < image.width; ++x) one(x);
      if (outside_x.empty()) continue;
      OCIO::PackedImageDesc desc(outside.data(), static_cast<long>(outside_x.size()), 1, 3);
      impl_->cpu->apply(desc);
      for (std::size_t i = 0; i < outside_x.size(); ++i)
        for (int k = 0; k < 3; ++k) out[3 * outside_x[i] + k] = to_code(outside[3 * i + k]);
    }
  });
}

void DisplayEncoder::encode_exact(const FrameImage& image, double exposure_scale, std::vector<std::uint8_t>& rgb8) const {
  rgb8.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  const float scale = static_cast<float>(exposure_scale);
  tbb::parallel_for(tbb::blocked_range<int>(0, image.height, 16), [&](const tbb::blocked_range<int>& rows) {
    std::vector<float> line(static_cast<std::size_t>(image.width) * 3);
    for (int y = rows.begin(); y < rows.end(); ++y) {
      for (int x = 0; x < image.width; ++x) {
        const Rgb& c = image.at(x, y);
        line[3 * x + 0] = c.r * scale;
        line[3 * x + 1] = c.g * scale;
        line[3 * x + 2] = c.b * scale;
      }
      OCIO::PackedImageDesc desc(line.data(), image.width, 1, 3);
      impl_->cpu->apply(desc);
      std::uint8_t* out = &rgb8[static_cast<std::size_t>(y) * image.width * 3];
      for (int i = 0; i < image.width * 3; ++i) out[i] = to_code(line[i]);
    }
  });
}

}  // namespace skyrender
