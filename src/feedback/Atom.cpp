#include "hscot/feedback/Atom.hpp"

#include "hscot/core/Error.hpp"

namespace hscot {

bool rowsConsistentWith(const std::vector<Vector>& rows, const Vector& w) {
  const double wNorm = w.norm();
  for (const Vector& v : rows) {
    if (v.size() != w.size())
      throwInvalid("rowsConsistentWith: a row has {} entries, expected d = {}", v.size(), w.size());
    if (w.dot(v) < -kTruthConsistencySlack * wNorm * v.norm()) return false;
  }
  return true;
}

}  // namespace hscot
