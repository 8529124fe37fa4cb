#include "datasets/random_precedence.h"

#include <algorithm>
#include <random>
#include <stdexcept>

namespace apart::datasets {

PrecedenceModel random_precedence(const RandomPrecedenceOptions& o) {
  if (o.parts == 0 || o.directions == 0 || o.directions > 26 || o.density < 0 || o.density > 1 || o.tools == 0)
    throw std::invalid_argument("random precedence: parts >= 1, 1 <= directions <= 26, 0 <= density <= 1, tools >= 1");
  std::mt19937 rng(o.seed);
  std::vector<std::string> names;
  for (size_t p = 0; p < o.parts; ++p) names.push_back("p" + std::to_string(p));
  // Axis directions first, then the rest of the cube's 26.
  std::vector<Vec3> all = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (std::abs(x) + std::abs(y) + std::abs(z) > 1) all.push_back({x, y, z});
  std::vector<DirectionCell> cells;
  for (size_t c = 0; c < o.directions; ++c) cells.push_back({0, all[c]});
  auto table = std::make_shared<BlockingTable>(names, cells, false);
  std::vector<size_t> order(o.parts), rank(o.parts);
  for (size_t i = 0; i < o.parts; ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  for (size_t i = 0; i < o.parts; ++i) rank[order[i]] = i;
  std::uniform_real_distribution<double> unit(0, 1);
  auto block = [&](size_t p, size_t c, size_t b) {
    for (Scope s : {Scope::global, Scope::local}) table->add_blocker(p, c, s, b);
  };
  for (size_t p = 0; p < o.parts && o.one_dependent; ++p) {
    const size_t open = std::uniform_int_distribution<size_t>(0, cells.size() - 1)(rng);
    for (size_t c = 0; c < cells.size(); ++c) {
      if (c == open) {
        if (rank[p] > 0 && unit(rng) >= o.density) block(p, c, order[std::uniform_int_distribution<size_t>(0, rank[p] - 1)(rng)]);
      } else if (o.parts > 1 && unit(rng) < o.density) {
        for (size_t b = 0; b < o.parts; ++b)
          if (b != p) block(p, c, b);
      } else if (o.parts > 1) {
        size_t b = std::uniform_int_distribution<size_t>(0, o.parts - 2)(rng);
        block(p, c, b < p ? b : b + 1);
      }
    }
  }
  for (size_t p = 0; p < o.parts && !o.one_dependent; ++p) {
    const size_t open = std::uniform_int_distribution<size_t>(0, cells.size() - 1)(rng);
    for (size_t c = 0; c < cells.size(); ++c)
      for (size_t b = 0; b < o.parts; ++b)
        if (b != p && unit(rng) < o.density && (c != open || rank[b] < rank[p])) block(p, c, b);
  }
  PrecedenceModel m;
  m.source = "random_precedence(parts=" + std::to_string(o.parts) + (o.one_dependent ? ", one_dependent" : "") +
             ", seed=" + std::to_string(o.seed) + ")";
  m.table = table;
  for (size_t p = 0; p < o.parts; ++p) {
    m.tools.push_back("t" + std::to_string(std::uniform_int_distribution<size_t>(0, o.tools - 1)(rng)));
    m.points.push_back({unit(rng), unit(rng), unit(rng)});
  }
  if (o.targets > o.parts) throw std::invalid_argument("random precedence: more targets than parts");
  std::vector<size_t> shuffled(o.parts);
  for (size_t i = 0; i < o.parts; ++i) shuffled[i] = i;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  std::sort(shuffled.begin(), shuffled.begin() + static_cast<long>(o.targets));
  for (size_t i = 0; i < o.targets; ++i) m.targets.push_back(names[shuffled[i]]);
  return m;
}

}  // namespace apart::datasets
