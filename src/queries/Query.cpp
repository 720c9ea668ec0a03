// Queries, answers and the query set's lookups (include/hscot/queries/Query.hpp).

#include "hscot/queries/Query.hpp"

#include "hscot/core/Error.hpp"

namespace hscot {

std::size_t QuerySet::environmentPosition(const Query& query) const {
  for (std::size_t i = 0; i < environments.size(); ++i)
    if (environments[i].environment == query.environment) return i;
  throwInvalid("query {}: environment {} is not in the file's environments", query.id, query.environment);
}

const QueryEnvironment& QuerySet::environmentOf(const Query& query) const {
  return environments[environmentPosition(query)];
}

const Query* QuerySet::find(std::string_view id) const {
  for (const Query& q : queries)
    if (q.id == id) return &q;
  return nullptr;
}

EnvironmentFamily queryFamily(const std::vector<QueryEnvironment>& environments, const Vector& w) {
  EnvironmentFamily family;
  family.name = "queries";
  family.trueReward = w;
  for (const QueryEnvironment& env : environments) family.mdps.push_back(env.mdp);
  return family;
}

std::vector<SolvedEnvironment> solveQueryEnvironments(const std::vector<QueryEnvironment>& environments,
                                                      const Vector& w, unsigned threads) {
  return solveFamily(queryFamily(environments, w), threads);
}

}  // namespace hscot
