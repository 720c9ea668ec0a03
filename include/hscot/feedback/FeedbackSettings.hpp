#pragma once
// Settings of candidate-feedback generation. Defaults are the paper's settings (docs/reference-behaviour.md §4); the
// authors' as-run behaviours that differ from the paper are options, collected by the reference profile.

#include "hscot/core/EnumNames.hpp"
#include "hscot/feedback/Modality.hpp"
#include "hscot/feedback/TeacherModel.hpp"

#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace hscot {

/// How demonstration candidates are formed.
enum class DemonstrationCandidates {
  EveryState,    ///< one atom per non-terminal state (the paper's setting)
  SampledStates,  ///< `demoCount` states drawn uniformly without replacement (capped at the number of states)
  Trajectories,   ///< `demoCount` optimal rollouts of `demoLength` steps from uniform non-terminal starts
};

/// What the halted trajectory of an E-stop does after the halt.
enum class EStopHalt {
  Stay,      ///< stays at s_t for the rest of the rollout's length (the paper's definition)
  Truncate,  ///< ends at s_t (the authors' code)
};

/// How the E-stop teacher picks the halt time t.
enum class EStopRule {
  BestHaltedReturn,  ///< rational: the t maximising the discounted return of the halted trajectory; none if
                     ///< continuing is at least as good. Boltzmann: halt-versus-continue at that t.
  Reference,         ///< the authors' rule: t = argmax_t [β c_t − logsumexp(β F, β c_t)] with undiscounted prefix
                     ///< returns c_t, full return F, evaluated in double precision (it saturates)
};

/// What an "equal" answer (TeacherModelKind::Equal, "can't tell") becomes.
enum class EqualAnswers {
  Pair,  ///< an atom with both rows v and −v: the learner reads w·v = 0 (a pair of weak rows)
  None,  ///< no atom: the answer is recorded nowhere, like a skipped query
};

inline constexpr std::array kEqualAnswersNames{
    EnumName<EqualAnswers>{EqualAnswers::Pair, "pair"},
    EnumName<EqualAnswers>{EqualAnswers::None, "none"},
};
inline constexpr std::array kDemonstrationCandidatesNames{
    EnumName<DemonstrationCandidates>{DemonstrationCandidates::EveryState, "every-state"},
    EnumName<DemonstrationCandidates>{DemonstrationCandidates::SampledStates, "sampled-states"},
    EnumName<DemonstrationCandidates>{DemonstrationCandidates::Trajectories, "trajectories"},
};
inline constexpr std::array kEStopHaltNames{
    EnumName<EStopHalt>{EStopHalt::Stay, "stay"},
    EnumName<EStopHalt>{EStopHalt::Truncate, "truncate"},
};
inline constexpr std::array kEStopRuleNames{
    EnumName<EStopRule>{EStopRule::BestHaltedReturn, "best-halted-return"},
    EnumName<EStopRule>{EStopRule::Reference, "reference"},
};

struct FeedbackSettings {
  std::vector<Modality> modalities{Modality::Demonstration};  ///< requested; only these are generated
  /// Generate demonstrations even when they are not requested, as the authors' GridWorld script does
  /// (docs/reference-behaviour.md §12.1; reference profile only). The cell's setting (its name) stays the requested list.
  bool alwaysAddDemonstrations = false;

  // Trajectory pool: trajsPerState random rollouts from every non-terminal state, at most maxHorizon steps.
  int trajsPerState = 500;
  int maxHorizon = 150;  ///< paper: GridWorld 150, LavaWorld 400

  /// Segments of at most L steps, sized for a person (docs/feedback.md "Segments"): 0 = off (the paper). With L ≥ 1
  /// the pool's rollouts stop after min(L, maxHorizon) steps, so every comparison, E-stop, correction and ranking
  /// candidate is a segment of at most L steps whose row is its discounted feature sum from its own start; a
  /// demonstrated walk has at most L steps. A rollout from seed σ of L steps is the first L steps of the one of
  /// maxHorizon steps from σ: a segment is the opening window of the trajectory the paper's setting would draw.
  int segmentLength = 0;
  /// The largest L accepted when the key is given (it must also be ≤ maxHorizon).
  static constexpr int kMaxSegmentLength = 100'000'000;
  /// `steps` capped at the segment length (unchanged when segments are off).
  [[nodiscard]] int segmentCap(int steps) const {
    return segmentLength > 0 && segmentLength < steps ? segmentLength : steps;
  }
  /// The pool's horizon: maxHorizon, or the segment length when that is shorter.
  [[nodiscard]] int rolloutHorizon() const { return segmentCap(maxHorizon); }

  // Budgets: totalBudget candidates per non-demonstration modality, split uniformly over the training
  // environments (the first environments get one more when it does not divide).
  int totalBudget = 10'000;

  // Demonstrations.
  DemonstrationCandidates demoCandidates = DemonstrationCandidates::EveryState;
  int demoCount = 1'800;
  int demoLength = 1;
  bool demoTieRows = false;  ///< also emit ψ(s,a*) − ψ(s,b) for tied optimal b (the authors' code; reference only)

  // E-stops.
  EStopHalt estopHalt = EStopHalt::Stay;
  EStopRule estopRule = EStopRule::BestHaltedReturn;
  /// β of the authors' rule (EStopRule::Reference only): GridWorld 10, the MiniGrid script as run 2. The rule is
  /// deterministic; it does not use betaOf(EStop).
  double estopReferenceBeta = 10.0;

  // Corrections: the best of the pool trajectories with the same start and correctionTrials fresh rollouts of the
  // same horizon.
  int correctionTrials = 5;

  /// The largest finite β accepted (a Boltzmann teacher's β, the E-stop rule's β). Beyond it β·value can overflow
  /// a double; such a teacher is the rational one: β = +∞.
  static constexpr double kMaxFiniteBeta = 1e9;
  /// The teacher model per modality (feedback/TeacherModel.hpp); rational by default.
  PerModality<TeacherModel> teacher = PerModality<TeacherModel>::filled(TeacherModel::rational());
  /// What "can't tell" answers of an equal:δ teacher become.
  EqualAnswers equalAnswers = EqualAnswers::Pair;

  /// The settings modalities declare themselves (ModalityDescriptor::options), "<modality>.<option>" → value; an
  /// option not set here has its declared default.
  std::map<std::string, int> modalityOptions;
  /// The value of modality m's option `name` (its default when unset). Throws std::invalid_argument for an option
  /// the modality does not declare.
  [[nodiscard]] int modalityOption(Modality m, std::string_view name) const;

  /// β of modality m's teacher: its Boltzmann β, +∞ for every other model.
  [[nodiscard]] double betaOf(Modality m) const { return teacher[m].beta(); }
  [[nodiscard]] bool requested(Modality m) const;
  /// Throws std::invalid_argument naming the bad setting.
  void validate() const;
};

}  // namespace hscot
