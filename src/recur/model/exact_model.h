#pragma once
// The exact numbers of a model built in exact mode (check --exact): the rational
// probabilities and rewards beside the double Model, which keeps the structure (states,
// rows, columns, labels) that the graph algorithms read. Entry k of `probs` is the exact
// value of matrix.vals[k].
#include <vector>

#include "recur/base/rational.h"

namespace recur::model {

struct ExactRewards {
  std::vector<Rational> state;   // per state; empty: none
  std::vector<Rational> choice;  // per row; empty: none
};

struct ExactModel {
  std::vector<Rational> probs;
  std::vector<ExactRewards> rewards;  // parallel to Model::rewards
};

}  // namespace recur::model
