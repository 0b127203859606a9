// "Did you mean" (sim/scene/closest_key.hpp).
#include "sim/scene/closest_key.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "sim/scene/dotted_name.hpp"

namespace chainscope::sim {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string closest_key(std::string_view prefix, std::string_view key, const std::vector<std::string_view>& known,
                        const std::vector<std::string>& elsewhere) {
  const auto full = [&](std::string_view k) { return prefix.empty() ? std::string(k) : fmt::format("{}.{}", prefix, k); };
  const std::size_t threshold = std::max<std::size_t>(2, key.size() / 3);
  std::string best;
  std::size_t best_d = threshold + 1;
  for (const auto k : known) {
    const auto d = edit_distance(key, k);
    if (d < best_d) best_d = d, best = full(k);
  }
  if (!best.empty()) return best;
  for (const auto& k : elsewhere) {
    const auto d = edit_distance(key, last_part(k));
    if (d < best_d) best_d = d, best = k;
  }
  if (!best.empty()) return best;
  for (const auto k : known)
    if (k.starts_with(key) || key.starts_with(k)) return full(k);
  return {};
}

}  // namespace chainscope::sim
