#pragma once
// The on-disk cache of precomputed scattering tables: one file per set of inputs, named by a
// 64-bit FNV-1a hash of a key that spells out every input (all atmosphere parameters, the table
// sizes, the number of orders, the solver version and the embedded spectral data), the key itself
// stored in the file and compared on load (so a hash collision is harmless). Files are written
// atomically; an unreadable or mismatched file is ignored and rewritten.
#include <filesystem>
#include <optional>
#include <string>

#include "core/atmosphere/atmosphere_parameters.h"
#include "core/radiative/scattering_tables.h"

namespace skyrender {

// Bump whenever the solver's method changes what the tables hold.
// 2: A_M stored over S(nu), internal steps 0.5, h0 = 100 m; 3: the ground segment of the incoming
// quadrature crowded toward the horizon as y^3 (never baked: wrong by +2.8 % at T = 10); 4: crowded
// as y^2 with 8 nodes instead of 6 (never baked); 5: only the coarse quadrature's ground segment
// (orders >= 3) crowded as y^2, 4 nodes instead of 3 Gauss-Legendre (multiple_scattering.cpp, kGroundCrowding);
// 6: 53 sun nodes, 0.5 deg apart over 88-96 deg (TableGrid), for the Earth's shadow.
inline constexpr int kScatteringSolverVersion = 6;

std::string scattering_cache_key(const AtmosphereParameters& parameters, const TableSizes& sizes, int orders);
std::filesystem::path scattering_cache_file(const std::filesystem::path& dir, const std::string& key);

std::optional<ScatteringTables> load_cached_tables(const std::filesystem::path& dir, const std::string& key);
// Creates the folder if needed. Throws RunError when the file cannot be written.
void store_cached_tables(const std::filesystem::path& dir, const std::string& key, const ScatteringTables& tables);

}  // namespace skyrender
