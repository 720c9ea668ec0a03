#pragma once
// Teacher models: how a simulated teacher turns w* into answers, one model per modality (`[feedback.teacher]`,
// docs/feedback.md "Teacher models"). After B-Pref's irrational teachers (Lee et al. 2021), for all four modalities.
//
// Every query offers options with values under w* (a return, or an action value Q*), and the rational teacher picks
// the best one. With g the value gap that decides the query (comparison: R(τ_i) − R(τ_j); E-stop: R(ξ_halted) −
// R(ξ_R) at the best halt time; correction: R(best alternative) − R(ξ_R); demonstration: Q*(s, best) − Q*(s, second
// best)), the models are
//
//   rational         the best option; no answer at an exact tie g = 0                       (paper §2.2)
//   boltzmann:β      option c with probability ∝ exp(β value(c))        (feedback/Teacher.hpp; β ∈ (0, 1e9])
//   mistake:p        the rational answer, replaced with probability p by a uniformly drawn other legal answer
//                    (comparison: the flipped preference; E-stop: "never" or another halt time; correction: keeping
//                    ξ_R or another of the alternatives offered; demonstration: another action)      (p ∈ [0, 1))
//   skip:δ           no answer when |g| < δ, else the rational answer                         (δ ≥ 0, return units)
//   equal:δ          "can't tell" when |g| < δ (for δ > 0 also at g = 0), else the rational answer: the atom holds
//                    both rows v and −v (w·v = 0, FeedbackSettings::equalAnswers = Pair) or no atom (None);
//                    demonstration: the actions within δ of the best are "as good", their rows come in ±pairs
//   myopic:γ'        the rational answer judged with discount γ' instead of the MDP's γ (returns Σ_t γ'^t r_{t+1},
//                    action values of the MDP solved at γ'); the rows stay in the MDP's γ         (γ' ∈ [0, 1))
//
// Each model is the rational teacher at its limit (β = ∞, p = 0, δ = 0, γ' = γ) atom for atom: at the limit it
// draws no random number the rational teacher does not draw. The parameter is written in the model's text
// ("mistake:0.1") with the shortest decimal that reads back to the same double.

#include "hscot/core/Rng.hpp"

#include <array>
#include <string>
#include <string_view>

namespace hscot {

enum class TeacherModelKind { Rational, Boltzmann, Mistake, Skip, Equal, Myopic };

struct TeacherModelName {
  TeacherModelKind kind;
  std::string_view name;
  std::string_view parameter;  ///< what the number after ':' is; empty for rational
};

inline constexpr std::array kTeacherModelNames{
    TeacherModelName{TeacherModelKind::Rational, "rational", ""},
    TeacherModelName{TeacherModelKind::Boltzmann, "boltzmann", "β"},
    TeacherModelName{TeacherModelKind::Mistake, "mistake", "p"},
    TeacherModelName{TeacherModelKind::Skip, "skip", "δ"},
    TeacherModelName{TeacherModelKind::Equal, "equal", "δ"},
    TeacherModelName{TeacherModelKind::Myopic, "myopic", "γ'"},
};

struct TeacherModel {
  TeacherModelKind kind = TeacherModelKind::Rational;
  double parameter = 0.0;  ///< β, p, δ or γ' (0 for rational)

  [[nodiscard]] static TeacherModel rational() { return {}; }
  /// β = +∞ gives the rational model.
  [[nodiscard]] static TeacherModel boltzmann(double beta);
  [[nodiscard]] static TeacherModel mistake(double p) { return {TeacherModelKind::Mistake, p}; }
  [[nodiscard]] static TeacherModel skip(double delta) { return {TeacherModelKind::Skip, delta}; }
  [[nodiscard]] static TeacherModel equal(double delta) { return {TeacherModelKind::Equal, delta}; }
  [[nodiscard]] static TeacherModel myopic(double gamma) { return {TeacherModelKind::Myopic, gamma}; }

  /// β of a Boltzmann model, +∞ for every other (they judge values exactly).
  [[nodiscard]] double beta() const;
  /// The discount the teacher judges with: γ' for myopic, else `mdpGamma`.
  [[nodiscard]] double judgingGamma(double mdpGamma) const {
    return kind == TeacherModelKind::Myopic ? parameter : mdpGamma;
  }
  bool operator==(const TeacherModel&) const = default;
};

/// The largest finite β, δ accepted (FeedbackSettings::kMaxFiniteBeta for β).
inline constexpr double kMaxTeacherThreshold = 1e12;

/// Throws std::invalid_argument naming the model and the admissible range when the parameter is out of range.
void validateTeacherModel(const TeacherModel& model);

/// "rational", "boltzmann:2", "mistake:0.1", "skip:0.05", "equal:0.05", "myopic:0.5"; "boltzmann:inf" is rational.
/// Throws std::invalid_argument with a one-line message (without a location; callers add theirs).
[[nodiscard]] TeacherModel parseTeacherModel(std::string_view text);

/// The kind's name in kTeacherModelNames ("boltzmann", "mistake", …).
[[nodiscard]] std::string_view teacherModelName(TeacherModelKind kind);

/// The model's text, which parseTeacherModel reads back to the same model.
[[nodiscard]] std::string toString(const TeacherModel& model);

/// "rational, boltzmann:β, mistake:p, skip:δ, equal:δ, myopic:γ'": the forms, for messages and docs.
[[nodiscard]] std::string teacherModelForms();

/// How an answer relates to the rational teacher's (recorded in every atom).
enum class TeacherAnswer {
  AsRational,  ///< the answer the rational teacher gives (with the MDP's γ)
  Changed,     ///< another answer: a Boltzmann sample, a mistake, a myopic judgement that differs
  Equal,       ///< "can't tell" (equal:δ)
};

inline constexpr std::array kTeacherAnswerNames{std::string_view("rational"), std::string_view("changed"),
                                                std::string_view("equal")};
[[nodiscard]] constexpr std::string_view toString(TeacherAnswer answer) {
  return kTeacherAnswerNames[static_cast<std::size_t>(answer)];
}

/// The answer to a binary query "first or second?".
enum class BinaryAnswer { First, Second, Equal, None };

struct BinaryDecision {
  BinaryAnswer answer = BinaryAnswer::None;
  TeacherAnswer provenance = TeacherAnswer::AsRational;
};

/// A binary query decided by `model`: gain = value(first) − value(second) under w* and the MDP's γ, judgedGain the
/// same as the teacher judges it (myopic: with γ'; every other model: equal to gain). Draws: Boltzmann one uniform
/// (none at gain = 0); mistake one uniform when p > 0 and there is a rational answer; the others none. The flip of a
/// mistake is First ↔ Second. Throws for a NaN gain.
[[nodiscard]] BinaryDecision decideBinary(const TeacherModel& model, double gain, double judgedGain, Rng& rng);

/// For mistake:p with p > 0, one uniform draw: true with probability p (the answer is replaced). No draw and false
/// for every other model and for p = 0.
[[nodiscard]] bool mistakeStrikes(const TeacherModel& model, Rng& rng);

}  // namespace hscot
