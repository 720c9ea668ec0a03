#include "hscot/teaching/TeacherRegistry.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/core/NamedEntries.hpp"
#include "hscot/teaching/Hscot.hpp"
#include "hscot/teaching/ImplicationHscot.hpp"
#include "hscot/teaching/KFoldHscot.hpp"
#include "hscot/teaching/LargestFirstTeacher.hpp"
#include "hscot/teaching/Scot.hpp"
#include "hscot/teaching/UniformTeacher.hpp"

#include <array>
#include <vector>

namespace hscot {
namespace {

/// The teachers, in report order (each entry is defined in its teacher's source file).
constexpr std::array kTeachers{&hscotTeacher,        &implicationHscotTeacher, &uniformTeacher,
                               &kFoldHscotTeacher,   &uniformKFoldTeacher,     &scotLargestTeacher,
                               &scotRandomTeacher,   &scotBestTeacher,         &largestFirstTeacher};

}  // namespace

std::span<const TeacherEntry> teacherRegistry() {
  static const std::vector<TeacherEntry> entries = makeEntries<TeacherEntry>(kTeachers);
  return entries;
}

const TeacherEntry* findTeacher(std::string_view name) { return findNamed(teacherRegistry(), name); }

const TeacherEntry& teacherNamed(std::string_view name) {
  const TeacherEntry* entry = findTeacher(name);
  if (entry == nullptr) throwInvalid("unknown teacher \"{}\" (known: {})", name, teacherNames());
  return *entry;
}

std::string teacherNames() { return joinNames(teacherRegistry()); }

const OptionList<TeacherOptions>& teacherOptions() {
  static const OptionList<TeacherOptions> options = [] {
    std::vector<OptionOwner<TeacherOptions>> owners;
    for (const TeacherEntry& teacher : teacherRegistry()) owners.push_back({teacher.name, teacher.options});
    return collectOptions<TeacherOptions>(owners);
  }();
  return options;
}

std::size_t teacherRank(std::string_view name) {
  const auto all = teacherRegistry();
  const TeacherEntry* entry = findNamed(all, name);
  return entry == nullptr ? all.size() : static_cast<std::size_t>(entry - all.data());
}

}  // namespace hscot
