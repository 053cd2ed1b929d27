#include "core/radiative/table_cache.h"

#include <cinttypes>
#include <cstdio>
#include <cstring>

#include "core/common/atomic_file.h"
#include "core/common/binary_file_reader.h"
#include "core/common/error.h"
#include "core/common/fnv1a.h"
#include "core/common/text.h"
#include "core/spectral/spectral_data.h"

namespace skyrender {
namespace {

// FNV-1a 64 of the raw bytes (core/common/fnv1a.h; not length-prefixed: the cache's file names
// and digests are those of the bytes alone).
std::uint64_t fnv1a64(const std::string& s) { return Fnv1a64().bytes(s.data(), s.size()).value(); }

std::string spectrum_digest(const Spectrum& s) {
  std::string bytes(reinterpret_cast<const char*>(s.v.data()), sizeof(double) * kSpectrumSamples);
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, fnv1a64(bytes));
  return buf;
}

}  // namespace

std::string scattering_cache_key(const AtmosphereParameters& p, const TableSizes& n, int orders) {
  std::string k = "skyrender-scattering v" + std::to_string(kScatteringSolverVersion);
  k += " Rg=" + format_number(p.ground_radius_m, 17) + " Rt=" + format_number(p.top_radius_m, 17);
  k += " betaR=" + format_number(p.rayleigh_beta_1um_per_m, 17) + " HR=" + format_number(p.rayleigh_scale_height_m, 17);
  k += " profile=" + std::to_string(static_cast<int>(p.molecular_profile));
  k += " T=" + format_number(p.turbidity, 17) + " alpha=" + format_number(p.angstrom_alpha, 17) + " Ha=" + format_number(p.aerosol_scale_height_m, 17);
  k += " ssa=" + format_number(p.aerosol_single_scattering_albedo, 17) + " g=" + format_number(p.aerosol_g, 17);
  k += " O3=" + format_number(p.ozone_column_du, 17) + " albedo=" + format_number(p.ground_albedo, 17);
  k += " sizes=" + std::to_string(n.r) + "," + std::to_string(n.mu_s) + "," + std::to_string(n.mu) + "," +
       std::to_string(n.phi) + "," + std::to_string(n.quad_up) + "," + std::to_string(n.quad_limb) + "," +
       std::to_string(n.quad_down) + "," + std::to_string(n.quad_phi);
  k += " orders=" + std::to_string(orders);
  k += " sun=" + spectrum_digest(solar_irradiance_W_m2_nm()) + " o3xs=" + spectrum_digest(ozone_cross_section_m2());
  return k;
}

std::filesystem::path scattering_cache_file(const std::filesystem::path& dir, const std::string& key) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "reference-scattering-%016" PRIx64 ".bin", fnv1a64(key));
  return dir / buf;
}

std::optional<ScatteringTables> load_cached_tables(const std::filesystem::path& dir, const std::string& key) {
  const std::filesystem::path file = scattering_cache_file(dir, key);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return std::nullopt;
  try {
    // The file: the key's length, the key, then the tables (store_cached_tables).
    BinaryFileReader in(file, "scattering-table file");
    if (in.get<std::uint64_t>() != key.size()) return std::nullopt;
    std::string stored(key.size(), '\0');
    in.take(stored.data(), stored.size());
    if (stored != key) return std::nullopt;
    return ScatteringTables::read(in);
  } catch (const InputError&) {
    return std::nullopt;  // corrupt or foreign: recompute and overwrite
  }
}

void store_cached_tables(const std::filesystem::path& dir, const std::string& key, const ScatteringTables& tables) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw RunError(dir.string() + ": cannot create the cache folder (" + ec.message() + ")");
  const std::uint64_t n = key.size();
  std::string bytes(reinterpret_cast<const char*>(&n), sizeof n);
  bytes += key;
  bytes += tables.serialize();
  write_file_atomically(scattering_cache_file(dir, key), bytes);
}

}  // namespace skyrender
