#pragma once
// Small text helpers shared by the schema, the validator and the CLI.
#include <string>
#include <string_view>
#include <vector>

namespace velarium::io {

// Edit distance (insert, delete, substitute, each cost 1).
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word`, or "" when none is close enough to be a
// plausible typo (distance at most max(2, |word|/3)). Case is ignored.
std::string nearestName(std::string_view word, const std::vector<std::string>& candidates);

// Shortest text that reads back as the same double (1.5e-05, not 1.5000000000000001e-05).
std::string formatReal(double value);

// "a, b, c"
std::string joinNames(const std::vector<std::string>& names, std::string_view separator = ", ");

}  // namespace velarium::io
