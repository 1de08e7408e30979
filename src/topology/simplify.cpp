#include "taut/topology/simplify.hpp"

#include <vector>

namespace taut::topology {
namespace {

struct Where {
  int component = -1, index = -1;
};

class Simplifier {
 public:
  explicit Simplifier(const Diagram& d) : d_(d) { index(); }

  // One move if any applies; false when the diagram is reduced.
  bool step(SimplifyStats& stats) {
    for (int c = 0; c < d_.component_count(); ++c) {
      const auto& seq = d_.components[c];
      const int m = static_cast<int>(seq.size());
      for (int i = 0; i < m; ++i) {
        const Pass& a = seq[i];
        const Pass& b = seq[(i + 1) % m];
        if (m >= 2 && a.crossing == b.crossing) {
          remove({a.crossing});
          ++stats.reidemeister_1;
          return true;
        }
        if (m >= 2 && a.over == b.over && a.crossing != b.crossing && bigon(a, b)) {
          remove({a.crossing, b.crossing});
          ++stats.reidemeister_2;
          return true;
        }
      }
    }
    return false;
  }

  Diagram result() const {
    Diagram out;
    std::vector<int> renumber(d_.signs.size(), -1);
    for (int x = 0; x < d_.crossing_count(); ++x) {
      if (!alive_[x]) continue;
      renumber[x] = out.crossing_count();
      out.signs.push_back(d_.signs[x]);
    }
    for (const auto& seq : d_.components) {
      std::vector<Pass> s;
      for (const Pass& p : seq) s.push_back({renumber[p.crossing], p.over});
      out.components.push_back(std::move(s));
    }
    return out;
  }

 private:
  // a, b consecutive passes of one strand on the same side; the other strand through both
  // crossings must pass them consecutively too (either order), and the signs must differ.
  bool bigon(const Pass& a, const Pass& b) const {
    if (d_.signs[a.crossing] == d_.signs[b.crossing]) return false;
    const Where wa = (a.over ? under_ : over_)[a.crossing];
    const Where wb = (b.over ? under_ : over_)[b.crossing];
    if (wa.component != wb.component) return false;
    const int m = static_cast<int>(d_.components[wa.component].size());
    return (wa.index + 1) % m == wb.index || (wb.index + 1) % m == wa.index;
  }

  void remove(const std::vector<int>& crossings) {
    for (int x : crossings) alive_[x] = false;
    for (auto& seq : d_.components) {
      std::vector<Pass> kept;
      for (const Pass& p : seq)
        if (alive_[p.crossing]) kept.push_back(p);
      seq = std::move(kept);
    }
    index();
  }

  void index() {
    over_.assign(d_.signs.size(), {});
    under_.assign(d_.signs.size(), {});
    alive_.resize(d_.signs.size(), true);
    for (int c = 0; c < d_.component_count(); ++c)
      for (int i = 0; i < static_cast<int>(d_.components[c].size()); ++i) {
        const Pass& p = d_.components[c][i];
        (p.over ? over_ : under_)[p.crossing] = {c, i};
      }
  }

  Diagram d_;
  std::vector<Where> over_, under_;
  std::vector<bool> alive_;
};

}  // namespace

Diagram simplify(const Diagram& d, SimplifyStats* stats) {
  validate_diagram(d);
  SimplifyStats local;
  Simplifier s(d);
  while (s.step(local)) {
  }
  if (stats) *stats = local;
  return s.result();
}

}  // namespace taut::topology
