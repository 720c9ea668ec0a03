#include "hscot/teaching/TeacherRegistry.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/teaching/Hscot.hpp"
#include "hscot/teaching/ImplicationHscot.hpp"
#include "hscot/teaching/LargestFirstTeacher.hpp"
#include "hscot/teaching/Scot.hpp"
#include "hscot/teaching/UniformTeacher.hpp"

#include <array>
#include <vector>

namespace hscot {
namespace {

/// The teachers, in report order (each entry is defined in its teacher's source file).
constexpr std::array kTeachers{&hscotTeacher,       &implicationHscotTeacher, &uniformTeacher,
                               &scotLargestTeacher, &scotRandomTeacher,       &largestFirstTeacher};

const std::vector<TeacherEntry>& entries() {
  static const std::vector<TeacherEntry> all = [] {
    std::vector<TeacherEntry> out;
    for (const auto entry : kTeachers) out.push_back(entry());
    return out;
  }();
  return all;
}

}  // namespace

std::span<const TeacherEntry> teacherRegistry() { return entries(); }

const TeacherEntry* findTeacher(std::string_view name) {
  for (const TeacherEntry& entry : entries())
    if (entry.name == name) return &entry;
  return nullptr;
}

const TeacherEntry& teacherNamed(std::string_view name) {
  const TeacherEntry* entry = findTeacher(name);
  if (entry == nullptr) throwInvalid("unknown teacher \"{}\" (known: {})", name, teacherNames());
  return *entry;
}

std::string teacherNames() {
  std::string names;
  for (const TeacherEntry& entry : entries()) names += (names.empty() ? "" : ", ") + std::string(entry.name);
  return names;
}

std::size_t teacherRank(std::string_view name) {
  const auto all = entries();
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].name == name) return i;
  return all.size();
}

}  // namespace hscot
