// "Did you mean": the known key closest to a misspelt one (docs/scene.md, section 1).
#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace chainscope::sim {

// Optimal string alignment distance: insertions, deletions, substitutions and transpositions
// of neighbours each cost one edit ("scael" is one edit from "scale").
std::size_t edit_distance(std::string_view a, std::string_view b);

// The key to suggest for the unknown key `key` in table `prefix` ("" for the top level), as a
// full dotted name, or "" when nothing is close. Tried in turn: a key of the same table
// within a third of the name's length (at least two edits); a key of another table with
// that last part (`elsewhere`, full dotted names: "speed" under [grains] -> intruder.speed);
// a key of the same table that starts with the name or that the name starts with
// ("packing" -> packing_fraction).
std::string closest_key(std::string_view prefix, std::string_view key, const std::vector<std::string_view>& known,
                        const std::vector<std::string>& elsewhere);

}  // namespace chainscope::sim
