// Agreement between respondents and majority answers (include/hscot/queries/RespondentAgreement.hpp).

#include "hscot/queries/RespondentAgreement.hpp"

#include "hscot/queries/QueryJson.hpp"

#include <algorithm>
#include <map>

namespace hscot {

std::string answerCategory(const QueryAnswer& answer) {
  nlohmann::json j = answerJson(answer);  // nlohmann::json keeps its keys sorted: a canonical dump
  j.erase("id");
  j.erase("seconds");
  return j.dump();
}

bool isAbstention(const QueryAnswer& answer) { return answer.kind == QueryAnswer::Kind::Skip; }

// Krippendorff (2011), "Computing Krippendorff's Alpha-Reliability", nominal data. For every pairable unit u (m_u ≥ 2
// values) each ordered pair of values (c, k) from two different coders adds 1/(m_u − 1) to the coincidence matrix
// o_ck; n_c = Σ_k o_ck, n = Σ_c n_c (the pairable values). With the nominal distance δ(c, k) = [c ≠ k]:
//   D_o = (1/n) Σ_{c≠k} o_ck,   D_e = (1/(n(n − 1))) Σ_{c≠k} n_c n_k,   α = 1 − D_o/D_e.
NominalAlpha krippendorffAlphaNominal(const std::vector<std::vector<std::string>>& units) {
  NominalAlpha out;
  std::map<std::string, double> nc;  // n_c
  double disagreeing = 0.0;          // Σ_{c≠k} o_ck
  for (const std::vector<std::string>& unit : units) {
    if (unit.size() < 2) continue;
    ++out.units;
    out.pairableValues += unit.size();
    const double m = static_cast<double>(unit.size());
    std::map<std::string, double> counts;
    for (const std::string& v : unit) counts[v] += 1.0;
    for (const auto& [c, count] : counts) {
      nc[c] += count;                                 // Σ_k o_ck = count·(m − 1)/(m − 1)
      disagreeing += count * (m - count) / (m - 1.0);  // pairs of c with another category
    }
  }
  const double n = static_cast<double>(out.pairableValues);
  if (out.units < 2) {
    out.undefined = out.units == 0 ? "no question was answered by two respondents"
                                   : "only one question was answered by two respondents";
    return out;
  }
  double expected = 0.0;  // Σ_{c≠k} n_c n_k = n² − Σ_c n_c²
  double squares = 0.0;
  for (const auto& [c, count] : nc) squares += count * count;
  expected = n * n - squares;
  out.observedDisagreement = disagreeing / n;
  out.expectedDisagreement = expected / (n * (n - 1.0));
  if (expected <= 0.0) {
    out.undefined = "no variation: every answer is the same";
    return out;
  }
  out.alpha = 1.0 - out.observedDisagreement / out.expectedDisagreement;
  return out;
}

MajorityAnswers majorityAnswers(const std::vector<std::vector<QueryAnswer>>& sheets,
                                const std::vector<std::string>& queryOrder) {
  MajorityAnswers out;
  for (const std::string& id : queryOrder) {
    // The categories given, in the order of their first respondent, with their counts and first answer.
    std::vector<std::string> categories;
    std::vector<std::size_t> counts, first;
    std::vector<const QueryAnswer*> answers;
    std::size_t given = 0;
    for (std::size_t r = 0; r < sheets.size(); ++r)
      for (const QueryAnswer& a : sheets[r]) {
        if (a.id != id || isAbstention(a)) continue;
        ++given;
        const std::string c = answerCategory(a);
        const auto it = std::find(categories.begin(), categories.end(), c);
        if (it == categories.end()) {
          categories.push_back(c);
          counts.push_back(1);
          first.push_back(r);
          answers.push_back(&a);
        } else {
          ++counts[static_cast<std::size_t>(it - categories.begin())];
        }
      }
    if (categories.empty()) continue;
    const std::size_t best = *std::max_element(counts.begin(), counts.end());
    // The first category reaching the top count is the one of the earliest respondent among the tied.
    const std::size_t chosen = static_cast<std::size_t>(std::find(counts.begin(), counts.end(), best) - counts.begin());
    if (std::count(counts.begin(), counts.end(), best) > 1) {
      MajorityTie tie{id, {}, first[chosen]};
      for (std::size_t c = 0; c < categories.size(); ++c)
        if (counts[c] == best) tie.tied.push_back(categories[c]);
      out.ties.push_back(std::move(tie));
    }
    QueryAnswer a = *answers[chosen];
    a.seconds.reset();
    out.answers.push_back(std::move(a));
    out.votes.push_back(best);
    out.given.push_back(given);
  }
  return out;
}

}  // namespace hscot
