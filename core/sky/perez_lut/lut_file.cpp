#include "core/sky/perez_lut/lut_file.h"

#include <bit>
#include <cmath>
#include <cstring>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/common/fnv1a.h"
#include "core/sky/perez_lut/perez_feasibility.h"

namespace skyrender {
namespace {

constexpr std::uint32_t kMaxAxis = 1024;
constexpr std::uint32_t kMaxString = 256;
constexpr std::size_t kCellBytes = (15 + 3 + 4) * 8 + 4 * 4;

class Writer {
 public:
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<char>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) out_.push_back(static_cast<char>(v >> (8 * i)));
  }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void str(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_ += s;
  }
  void raw(const char* p, std::size_t n) { out_.append(p, n); }
  std::string& bytes() { return out_; }

 private:
  std::string out_;
};

class Reader {
 public:
  Reader(std::string_view b, const std::string& file) : b_(b), file_(file) {}
  std::uint32_t u32() {
    need(4);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(b_[pos_ + i])) << (8 * i);
    pos_ += 4;
    return v;
  }
  std::uint64_t u64() {
    need(8);
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b_[pos_ + i])) << (8 * i);
    pos_ += 8;
    return v;
  }
  double f64() { return std::bit_cast<double>(u64()); }
  std::string str(const char* what) {
    const std::uint32_t n = u32();
    if (n > kMaxString) fail(std::string(what) + " is " + std::to_string(n) + " bytes long (corrupt header)");
    need(n);
    std::string s(b_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  std::size_t pos() const { return pos_; }
  [[noreturn]] void fail(const std::string& why) const { throw InputError(file_ + ": not a valid thesis LUT: " + why); }

 private:
  void need(std::size_t n) const {
    if (pos_ + n > b_.size())
      fail("truncated (" + std::to_string(b_.size()) + " bytes, the header needs more)");
  }
  std::string_view b_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

void check_axis(const Reader& r, const std::vector<double>& axis, const char* name) {
  for (std::size_t i = 0; i < axis.size(); ++i) {
    if (!std::isfinite(axis[i])) r.fail(std::string(name) + " has a non-finite value");
    if (i > 0 && !(axis[i] > axis[i - 1])) r.fail(std::string(name) + " is not strictly increasing");
  }
}

}  // namespace

std::uint64_t lut_checksum(std::string_view serialized) {
  if (serialized.size() < 8) return 0;
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(serialized[serialized.size() - 8 + i])) << (8 * i);
  return v;
}

std::string serialize_lut(const ThesisLut& lut) {
  Writer w;
  w.raw(kLutMagic, sizeof kLutMagic);
  w.u32(kLutFormatVersion);
  w.u32(static_cast<std::uint32_t>(lut.grid.layer_altitudes_m.size()));
  w.u32(static_cast<std::uint32_t>(lut.grid.turbidities.size()));
  w.u32(static_cast<std::uint32_t>(lut.grid.sun_zeniths_deg.size()));
  w.u32(static_cast<std::uint32_t>(lut.horizon_mapping));
  w.u32(static_cast<std::uint32_t>(lut.direction_set));
  w.u32(lut.direction_count);
  w.u64(lut.atmosphere_hash);
  w.u64(lut.input_hash);
  w.str(lut.solver_name);
  w.str(lut.solver_version);
  for (double v : lut.grid.layer_altitudes_m) w.f64(v);
  for (double v : lut.grid.turbidities) w.f64(v);
  for (double v : lut.grid.sun_zeniths_deg) w.f64(v);
  for (const LutCell& c : lut.cells) {
    for (const PerezCoefficients& k : c.perez)
      for (double v : k.as_array()) w.f64(v);
    w.f64(c.zenith_Y_cd_m2);
    w.f64(c.zenith_x);
    w.f64(c.zenith_y);
    w.f64(c.fit.rms_rel_Y);
    w.f64(c.fit.max_rel_Y);
    w.f64(c.fit.max_abs_dx);
    w.f64(c.fit.max_abs_dy);
    for (std::uint32_t it : c.fit.iterations) w.u32(it);
    w.u32(c.fit.converged ? 1u : 0u);
  }
  const std::uint64_t sum = fnv1a64(w.bytes());
  w.u64(sum);
  return std::move(w.bytes());
}

ThesisLut parse_lut(std::string_view bytes, const std::string& file_name) {
  Reader r(bytes, file_name);
  if (bytes.size() < sizeof kLutMagic || std::memcmp(bytes.data(), kLutMagic, sizeof kLutMagic) != 0)
    r.fail("wrong magic (expected \"SKYRLUT\\x1a\" at byte 0)");
  Reader h(bytes.substr(sizeof kLutMagic), file_name);
  const std::uint32_t version = h.u32();
  if (version != kLutFormatVersion)
    r.fail("format version " + std::to_string(version) + ", this build reads version " +
           std::to_string(kLutFormatVersion));
  ThesisLut lut;
  const std::uint32_t nl = h.u32(), nt = h.u32(), ns = h.u32();
  if (nl < 1 || nl > kMaxAxis || nt < 1 || nt > kMaxAxis || ns < 1 || ns > kMaxAxis)
    r.fail("grid of " + std::to_string(nl) + " x " + std::to_string(nt) + " x " + std::to_string(ns) +
           " cells (each axis must hold 1 to 1024 values)");
  const std::uint32_t mapping = h.u32(), dirs = h.u32();
  if (mapping > 1) r.fail("unknown horizon mapping " + std::to_string(mapping));
  if (dirs > 1) r.fail("unknown direction set " + std::to_string(dirs));
  lut.horizon_mapping = static_cast<HorizonMapping>(mapping);
  lut.direction_set = static_cast<DirectionSet>(dirs);
  lut.direction_count = h.u32();
  lut.atmosphere_hash = h.u64();
  lut.input_hash = h.u64();
  lut.solver_name = h.str("the solver name");
  lut.solver_version = h.str("the solver version");

  const std::size_t cells = std::size_t{nl} * nt * ns;
  const std::size_t expected = sizeof kLutMagic + h.pos() + 8 * (std::size_t{nl} + nt + ns) + cells * kCellBytes + 8;
  if (bytes.size() < expected)
    r.fail("truncated (" + std::to_string(bytes.size()) + " bytes, the header announces " + std::to_string(expected) + ")");
  if (bytes.size() > expected)
    r.fail(std::to_string(bytes.size() - expected) + " unexpected bytes after the end (" + std::to_string(expected) +
           " announced)");
  const std::uint64_t stored = lut_checksum(bytes);
  const std::uint64_t actual = fnv1a64(bytes.substr(0, bytes.size() - 8));
  if (stored != actual) r.fail("checksum mismatch (the file is corrupt)");

  auto axis = [&](std::uint32_t n) {
    std::vector<double> v(n);
    for (double& x : v) x = h.f64();
    return v;
  };
  lut.grid.layer_altitudes_m = axis(nl);
  lut.grid.turbidities = axis(nt);
  lut.grid.sun_zeniths_deg = axis(ns);
  check_axis(r, lut.grid.layer_altitudes_m, "the layer altitudes");
  check_axis(r, lut.grid.turbidities, "the turbidities");
  check_axis(r, lut.grid.sun_zeniths_deg, "the sun zeniths");
  lut.cells.resize(cells);
  for (std::size_t i = 0; i < cells; ++i) {
    LutCell& c = lut.cells[i];
    for (PerezCoefficients& k : c.perez) {
      double p[5];
      for (double& v : p) v = h.f64();
      k = PerezCoefficients::from_array(p);
    }
    c.zenith_Y_cd_m2 = h.f64();
    c.zenith_x = h.f64();
    c.zenith_y = h.f64();
    c.fit.rms_rel_Y = h.f64();
    c.fit.max_rel_Y = h.f64();
    c.fit.max_abs_dx = h.f64();
    c.fit.max_abs_dy = h.f64();
    for (std::uint32_t& it : c.fit.iterations) it = h.u32();
    c.fit.converged = h.u32() != 0;
    bool finite = std::isfinite(c.zenith_Y_cd_m2) && std::isfinite(c.zenith_x) && std::isfinite(c.zenith_y);
    for (const PerezCoefficients& k : c.perez)
      for (double v : k.as_array()) finite = finite && std::isfinite(v);
    if (!finite) r.fail("cell " + std::to_string(i) + " holds a non-finite value");
    // The run-time sky is finite and positive only inside the feasible region (perez_feasibility.h).
    const double c_zenith = lut.horizon_mapping == HorizonMapping::kCosineOffset
                             ? 1.0 + std::sin(horizon_dip_rad(lut.grid.layer_altitudes_m[i / (std::size_t{nt} * ns)]))
                             : 1.0;
    for (const PerezCoefficients& k : c.perez)
      if (!perez_feasible(k, c_zenith))
        r.fail("cell " + std::to_string(i) + " has Perez coefficients outside the fit's bounds");
    if (!(c.zenith_Y_cd_m2 >= 0.0) || !(c.zenith_x > 0.0 && c.zenith_x < 1.0) || !(c.zenith_y > 0.0 && c.zenith_y < 1.0))
      r.fail("cell " + std::to_string(i) + " has an impossible zenith colour");
  }
  return lut;
}

void write_lut(const std::filesystem::path& path, const ThesisLut& lut) { write_file_atomically(path, serialize_lut(lut)); }

ThesisLut read_lut(const std::filesystem::path& path) { return parse_lut(read_file(path), path.string()); }

}  // namespace skyrender
