#pragma once
// The feedback modalities (paper §2.2), and PerModality<T>: one T per modality, indexed by the modality itself.
//
// The modalities are an open set: adding one is its own files plus one entry in each of two lists checked against
// each other at compile time, the enumerator below with its names in kModalityNames, and the payload alternative
// of AtomPayload (feedback/Atom.hpp, same order: a mismatch fails a static_assert there). Its own files are
// src/feedback/<Name>.cpp (generator, rows, payload JSON: modalityDescriptorOf<Payload>, feedback/ModalityTable.hpp)
// and src/queries/<Name>Question.cpp (the question people answer: questionDescriptorOf<Payload>,
// queries/QuestionDescriptor.hpp); a modality without either does not link. docs/development.md walks through it.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace hscot {

enum class Modality { Demonstration, Comparison, EStop, Correction, Ranking };

/// How a likelihood reads the rows of one answer of the modality (the Bayesian learner's factor per atom, with
/// x_i = β w·v_i of its rows v_1..v_m):
///   BradleyTerry  each row its own binary choice:        Π_i σ(x_i)
///   Softmax       one choice among m + 1 options, the chosen one against each other:  1 / (1 + Σ_i e^{−x_i})
///   PlackettLuce  an order of m + 1 options, row i = option i minus option i + 1 (best first):
///                 Π_i 1 / (1 + Σ_{j>i} e^{−(x_i + … + x_{j−1})})
enum class ModalityLikelihood { BradleyTerry, Softmax, PlackettLuce };

/// The names of each modality, in the enumerators' order.
struct ModalityNames {
  Modality modality;
  std::string_view name;    ///< in configs and result files: "demonstration"
  std::string_view label;   ///< in figures, short as the paper's: "Demo" (settings read "Demo+E-stop")
  std::string_view column;  ///< a table column of at most 6 characters: "demo"
  ModalityLikelihood likelihood = ModalityLikelihood::BradleyTerry;
  /// Listed in every result file's per-modality tables (the paper's four). A modality added later is listed only
  /// where a cell requests it, so that adding one leaves existing files' bytes and hashes unchanged.
  bool listedAlways = false;
};

inline constexpr std::array kModalityNames{
    ModalityNames{.modality = Modality::Demonstration, .name = "demonstration", .label = "Demo", .column = "demo",
                  .likelihood = ModalityLikelihood::Softmax, .listedAlways = true},
    ModalityNames{.modality = Modality::Comparison, .name = "comparison", .label = "Comparison", .column = "comp",
                  .likelihood = ModalityLikelihood::BradleyTerry, .listedAlways = true},
    ModalityNames{.modality = Modality::EStop, .name = "estop", .label = "E-stop", .column = "estop",
                  .likelihood = ModalityLikelihood::BradleyTerry, .listedAlways = true},
    ModalityNames{.modality = Modality::Correction, .name = "correction", .label = "Correction", .column = "corr",
                  .likelihood = ModalityLikelihood::BradleyTerry, .listedAlways = true},
    ModalityNames{.modality = Modality::Ranking, .name = "ranking", .label = "Ranking", .column = "rank",
                  .likelihood = ModalityLikelihood::PlackettLuce, .listedAlways = false},
};

inline constexpr std::size_t kModalityCount = kModalityNames.size();

/// The modality's position in every per-modality list.
[[nodiscard]] constexpr std::size_t modalityIndex(Modality modality) { return static_cast<std::size_t>(modality); }

namespace detail {
constexpr bool modalityNamesInOrder() {
  for (std::size_t i = 0; i < kModalityNames.size(); ++i)
    if (modalityIndex(kModalityNames[i].modality) != i) return false;
  return true;
}
constexpr std::array<Modality, kModalityCount> allModalities() {
  std::array<Modality, kModalityCount> out{};
  for (std::size_t i = 0; i < kModalityCount; ++i) out[i] = kModalityNames[i].modality;
  return out;
}
}  // namespace detail
static_assert(detail::modalityNamesInOrder(), "kModalityNames must list the modalities in the enumerators' order");

/// Every modality, in the enumerators' order (the order of atom lists and result files).
inline constexpr std::array<Modality, kModalityCount> kAllModalities = detail::allModalities();

/// Whether `order` lists every modality exactly once (for fixed orders such as a figure's).
[[nodiscard]] constexpr bool isModalityOrder(const std::array<Modality, kModalityCount>& order) {
  for (const Modality m : kAllModalities) {
    std::size_t seen = 0;
    for (const Modality o : order) seen += o == m ? 1 : 0;
    if (seen != 1) return false;
  }
  return true;
}

/// The name configs use ("demonstration", "comparison", "estop", "correction").
[[nodiscard]] constexpr std::string_view toString(Modality modality) {
  const std::size_t i = modalityIndex(modality);
  return i < kModalityCount ? kModalityNames[i].name : std::string_view("unknown");
}

/// The label figures use ("Demo", "Comparison", "E-stop", "Correction").
[[nodiscard]] constexpr std::string_view modalityLabel(Modality modality) {
  const std::size_t i = modalityIndex(modality);
  return i < kModalityCount ? kModalityNames[i].label : std::string_view("unknown");
}

/// The names of `modality`.
[[nodiscard]] constexpr const ModalityNames& modalityNames(Modality modality) {
  return kModalityNames[modalityIndex(modality)];
}

/// The modalities a file lists for a cell that requests `requested`: every listedAlways one and the requested others,
/// in the enumerators' order.
template <typename Requested>
[[nodiscard]] constexpr bool modalityListed(Modality modality, const Requested& requested) {
  if (modalityNames(modality).listedAlways) return true;
  for (const Modality m : requested)
    if (m == modality) return true;
  return false;
}

/// The modality called `name`, or nothing.
[[nodiscard]] constexpr std::optional<Modality> modalityFromString(std::string_view name) {
  for (const ModalityNames& entry : kModalityNames)
    if (entry.name == name) return entry.modality;
  return std::nullopt;
}

/// One T per modality, indexed by Modality (an integer index does not compile), in kAllModalities order.
template <typename T>
struct PerModality {
  std::array<T, kModalityCount> values{};

  [[nodiscard]] constexpr T& operator[](Modality m) { return values[modalityIndex(m)]; }
  [[nodiscard]] constexpr const T& operator[](Modality m) const { return values[modalityIndex(m)]; }
  [[nodiscard]] constexpr auto begin() { return values.begin(); }
  [[nodiscard]] constexpr auto end() { return values.end(); }
  [[nodiscard]] constexpr auto begin() const { return values.begin(); }
  [[nodiscard]] constexpr auto end() const { return values.end(); }
  [[nodiscard]] static constexpr std::size_t size() { return kModalityCount; }
  /// The same value for every modality.
  [[nodiscard]] static constexpr PerModality filled(const T& value) {
    PerModality out;
    out.values.fill(value);
    return out;
  }
  bool operator==(const PerModality&) const = default;
};

}  // namespace hscot
