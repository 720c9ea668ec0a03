#pragma once
// Tiny hand-solvable MDPs shared by the mdp tests (entering-reward convention: r = w·φ(s'), V(terminal) = 0).

#include "hscot/mdp/Mdp.hpp"

namespace hscot::testing {

// A chain s0 → s1 → s2 (terminal) with actions a0 = "right" and a1 = "stay" (a self-loop), 1 feature,
// φ = [0, −1, 10]. With w = [1] and γ = 0.9: V(1) = 10 (right), V(0) = −1 + γ·10 = 8 (right);
// Q(0, stay) = 0 + γV(0) = 7.2, Q(1, stay) = −1 + γV(1) = 8.
inline Mdp chainMdp(double gamma = 0.9) {
  MdpSpec spec;
  spec.numStates = 3;
  spec.numActions = 2;
  spec.transitions = {{{1, 1.0}}, {{0, 1.0}}, {{2, 1.0}}, {{1, 1.0}}, {{2, 1.0}}, {{2, 1.0}}};
  spec.features = Matrix(3, 1);
  spec.features << 0.0, -1.0, 10.0;
  spec.gamma = gamma;
  spec.terminals = {2};
  return Mdp(std::move(spec));
}

// s0 chooses between s1 (a0) and s2 (a1); s1 and s2 both lead to terminal s3 (both actions). φ(s1) = [1, 0],
// φ(s2) = [0, 1], φ(s3) = φ3. With w = [1, 1 − δ] the two choices at s0 differ by exactly δ.
inline Mdp forkMdp(double gamma = 0.9, double phi3x = 0.0, double phi3y = 0.0) {
  MdpSpec spec;
  spec.numStates = 4;
  spec.numActions = 2;
  spec.transitions = {{{1, 1.0}}, {{2, 1.0}}, {{3, 1.0}}, {{3, 1.0}},
                      {{3, 1.0}}, {{3, 1.0}}, {{3, 1.0}}, {{3, 1.0}}};
  spec.features = Matrix::Zero(4, 2);
  spec.features(1, 0) = 1.0;
  spec.features(2, 1) = 1.0;
  spec.features(3, 0) = phi3x;
  spec.features(3, 1) = phi3y;
  spec.gamma = gamma;
  spec.terminals = {3};
  return Mdp(std::move(spec));
}

}  // namespace hscot::testing
