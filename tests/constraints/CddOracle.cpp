#include "constraints/CddOracle.hpp"

#define GMPRATIONAL
#include <cddlib/setoper.h>
#include <cddlib/cdd.h>

#include <dlfcn.h>

#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

namespace hscot::testing {
namespace {

template <typename Function>
Function symbol(void* library, const char* name) {
  void* address = dlsym(library, name);
  if (address == nullptr) throw std::runtime_error(std::string("cddlib oracle: no symbol ") + name);
  Function function;
  static_assert(sizeof(function) == sizeof(address));
  std::memcpy(&function, &address, sizeof(function));
  return function;
}

/// libcddgmp in its own namespace; never unloaded. Only declarations from cdd.h are used (through decltype), never
/// called directly.
struct Cdd {
  Cdd() {
    void* library = dlmopen(LM_ID_NEWLM, "libcddgmp.so.0", RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) throw std::runtime_error(std::string("cddlib oracle: ") + dlerror());
    createMatrix = symbol<decltype(&dd_CreateMatrix)>(library, "dd_CreateMatrix");
    freeMatrix = symbol<decltype(&dd_FreeMatrix)>(library, "dd_FreeMatrix");
    canonicalize = symbol<decltype(&dd_MatrixCanonicalize)>(library, "dd_MatrixCanonicalize");
    member = symbol<decltype(&set_member)>(library, "set_member");
    freeSet = symbol<decltype(&set_free)>(library, "set_free");
    setRational = symbol<void (*)(mpq_ptr, long, unsigned long)>(library, "__gmpq_set_si");
    freeMemory = symbol<void (*)(void*)>(library, "free");  // the namespace's libc, not ours
    symbol<decltype(&dd_set_global_constants)>(library, "dd_set_global_constants")();
  }
  decltype(&dd_CreateMatrix) createMatrix;
  decltype(&dd_FreeMatrix) freeMatrix;
  decltype(&dd_MatrixCanonicalize) canonicalize;
  decltype(&set_member) member;
  decltype(&set_free) freeSet;
  void (*setRational)(mpq_ptr, long, unsigned long);
  void (*freeMemory)(void*);
};

}  // namespace

CddCanonical cddCanonicalize(const std::vector<std::vector<long>>& rows) {
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  static const Cdd cdd;
  if (rows.empty()) throw std::invalid_argument("cddCanonicalize: no rows");
  const auto n = static_cast<dd_rowrange>(rows.size());
  const auto d = static_cast<dd_colrange>(rows.front().size());
  dd_MatrixPtr matrix = cdd.createMatrix(n, d + 1);
  matrix->representation = dd_Inequality;
  matrix->numbtype = dd_Rational;
  for (dd_rowrange i = 0; i < n; ++i) {
    const auto& row = rows[static_cast<std::size_t>(i)];
    if (static_cast<dd_colrange>(row.size()) != d) throw std::invalid_argument("cddCanonicalize: ragged rows");
    cdd.setRational(matrix->matrix[i][0], 0, 1);
    for (dd_colrange j = 0; j < d; ++j) cdd.setRational(matrix->matrix[i][j + 1], row[static_cast<std::size_t>(j)], 1);
  }
  dd_rowset implicit = nullptr, redundant = nullptr;
  dd_rowindex newPosition = nullptr;
  dd_ErrorType error = dd_NoError;
  const dd_boolean ok = cdd.canonicalize(&matrix, &implicit, &redundant, &newPosition, &error);
  if (!ok || error != dd_NoError) {
    cdd.freeMatrix(matrix);
    throw std::runtime_error("cddCanonicalize: dd_MatrixCanonicalize failed, error " + std::to_string(error));
  }
  CddCanonical result;
  for (dd_rowrange i = 1; i <= n; ++i) {
    if (cdd.member(i, implicit)) result.implicitEqualities.push_back(static_cast<std::size_t>(i - 1));
    if (cdd.member(i, redundant)) result.redundant.push_back(static_cast<std::size_t>(i - 1));
  }
  for (dd_rowrange i = 1; i <= matrix->rowsize; ++i) {
    if (cdd.member(i, matrix->linset)) {
      ++result.equations;
    } else {
      ++result.inequalities;
    }
  }
  cdd.freeSet(implicit);
  cdd.freeSet(redundant);
  cdd.freeMemory(newPosition);  // allocated by the namespace's own libc, so freed by it too
  cdd.freeMatrix(matrix);
  return result;
}

}  // namespace hscot::testing
