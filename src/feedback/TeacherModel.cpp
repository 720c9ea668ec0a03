#include "hscot/feedback/TeacherModel.hpp"

#include "hscot/core/Error.hpp"
#include "hscot/feedback/FeedbackSettings.hpp"
#include "hscot/feedback/Teacher.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace hscot {
namespace {

const TeacherModelName& entryOf(TeacherModelKind kind) {
  for (const TeacherModelName& entry : kTeacherModelNames)
    if (entry.kind == kind) return entry;
  throwInvalid("teacher model: kind {} is not a model", static_cast<int>(kind));
}

/// The rational answer to a binary query with this gain.
BinaryAnswer rationalAnswer(double gain) {
  if (gain > 0.0) return BinaryAnswer::First;
  if (gain < 0.0) return BinaryAnswer::Second;
  return BinaryAnswer::None;
}

}  // namespace

std::string_view teacherModelName(TeacherModelKind kind) { return entryOf(kind).name; }

TeacherModel TeacherModel::boltzmann(double beta) {
  if (beta == std::numeric_limits<double>::infinity()) return rational();
  return {TeacherModelKind::Boltzmann, beta};
}

double TeacherModel::beta() const {
  return kind == TeacherModelKind::Boltzmann ? parameter : std::numeric_limits<double>::infinity();
}

void validateTeacherModel(const TeacherModel& model) {
  const double x = model.parameter;
  switch (model.kind) {
    case TeacherModelKind::Rational:
      return;
    case TeacherModelKind::Boltzmann:
      if (!(x > 0.0 && x <= FeedbackSettings::kMaxFiniteBeta))
        throwInvalid("boltzmann: β must be in (0, {:g}], or inf for the rational teacher; got {:.6g}",
                     FeedbackSettings::kMaxFiniteBeta, x);
      return;
    case TeacherModelKind::Mistake:
      if (!(x >= 0.0 && x < 1.0)) throwInvalid("mistake: p must be in [0, 1); got {:.6g}", x);
      return;
    case TeacherModelKind::Skip:
    case TeacherModelKind::Equal:
      if (!(x >= 0.0 && x <= kMaxTeacherThreshold))
        throwInvalid("{}: δ must be in [0, {:g}] (a return gap); got {:.6g}", entryOf(model.kind).name,
                     kMaxTeacherThreshold, x);
      return;
    case TeacherModelKind::Myopic:
      if (!(x >= 0.0 && x < 1.0)) throwInvalid("myopic: γ' must be in [0, 1); got {:.6g}", x);
      return;
  }
  throwInvalid("teacher model: kind {} is not a model", static_cast<int>(model.kind));
}

TeacherModel parseTeacherModel(std::string_view text) {
  const std::size_t colon = text.find(':');
  const std::string_view name = text.substr(0, colon);
  const TeacherModelName* entry = nullptr;
  for (const TeacherModelName& candidate : kTeacherModelNames)
    if (candidate.name == name) entry = &candidate;
  if (entry == nullptr)
    throwInvalid("unknown teacher model \"{}\" (expected {})", text, teacherModelForms());
  if (entry->kind == TeacherModelKind::Rational) {
    if (colon != std::string_view::npos) throwInvalid("\"{}\": rational takes no parameter", text);
    return TeacherModel::rational();
  }
  if (colon == std::string_view::npos)
    throwInvalid("\"{}\": expected {}:{} (a number after ':')", text, entry->name, entry->parameter);
  const std::string_view number = text.substr(colon + 1);
  double value = 0.0;
  if (number == "inf" || number == "+inf") {
    value = std::numeric_limits<double>::infinity();
  } else {
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (error != std::errc() || end != number.data() + number.size() || number.empty())
      throwInvalid("\"{}\": {} is not a number", text, number.empty() ? std::string("(nothing)")
                                                                      : "\"" + std::string(number) + "\"");
  }
  TeacherModel model{entry->kind, value};
  if (model.kind == TeacherModelKind::Boltzmann) model = TeacherModel::boltzmann(value);
  validateTeacherModel(model);
  return model;
}

std::string toString(const TeacherModel& model) {
  if (model.kind == TeacherModelKind::Rational) return "rational";
  return fmt::format("{}:{}", entryOf(model.kind).name, model.parameter);  // {} is the shortest round-trip form
}

std::string teacherModelForms() {
  std::string forms;
  for (const TeacherModelName& entry : kTeacherModelNames) {
    if (!forms.empty()) forms += ", ";
    forms += entry.parameter.empty() ? std::string(entry.name) : fmt::format("{}:{}", entry.name, entry.parameter);
  }
  return forms;
}

BinaryDecision decideBinary(const TeacherModel& model, double gain, double judgedGain, Rng& rng) {
  if (std::isnan(gain) || std::isnan(judgedGain)) throwInvalid("decideBinary: the value gap is NaN, expected a number");
  const BinaryAnswer rational = rationalAnswer(gain);
  const auto decided = [&](BinaryAnswer answer) {
    return BinaryDecision{answer, answer == rational ? TeacherAnswer::AsRational : TeacherAnswer::Changed};
  };
  switch (model.kind) {
    case TeacherModelKind::Rational:
      return decided(rational);
    case TeacherModelKind::Myopic:
      return decided(rationalAnswer(judgedGain));
    case TeacherModelKind::Boltzmann:
      if (gain == 0.0) return decided(BinaryAnswer::None);
      return decided(sampleBinaryChoice(model.parameter, gain, rng) == BinaryChoice::First ? BinaryAnswer::First
                                                                                            : BinaryAnswer::Second);
    case TeacherModelKind::Mistake:
      if (rational == BinaryAnswer::None || !mistakeStrikes(model, rng)) return decided(rational);
      return decided(rational == BinaryAnswer::First ? BinaryAnswer::Second : BinaryAnswer::First);
    case TeacherModelKind::Skip:
      return decided(std::abs(gain) < model.parameter ? BinaryAnswer::None : rational);
    case TeacherModelKind::Equal:
      if (std::abs(gain) < model.parameter) return {BinaryAnswer::Equal, TeacherAnswer::Equal};
      return decided(rational);
  }
  throwInvalid("decideBinary: kind {} is not a model", static_cast<int>(model.kind));
}

bool mistakeStrikes(const TeacherModel& model, Rng& rng) {
  if (model.kind != TeacherModelKind::Mistake || model.parameter == 0.0) return false;
  return rng.uniform() < model.parameter;
}

}  // namespace hscot
