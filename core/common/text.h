#pragma once
// Small text helpers shared by every message and file writer: numbers with a chosen number of
// significant digits, and the "did you mean" of unknown names.
#include <string>
#include <vector>

namespace skyrender {

// printf's %.{digits}g: "0.1", "1e+06", "6360000" (digits 7). Non-finite values print as
// "nan", "inf", "-inf".
std::string format_number(double v, int significant_digits = 6);

// Levenshtein distance between two names.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The known name nearest to `name`, or "" when none is near enough to be a likely typo (within
// max(3, |name| / 2) edits).
std::string nearest_name(const std::string& name, const std::vector<std::string>& known);

}  // namespace skyrender
