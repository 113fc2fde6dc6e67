#include "recur/model/model.h"

#include <cmath>

#include "recur/base/error.h"

namespace recur::model {

const char* model_type_name(ModelType t) {
  switch (t) {
    case ModelType::Dtmc:
      return "dtmc";
    case ModelType::Mdp:
      return "mdp";
    case ModelType::Pomdp:
      return "pomdp";
  }
  return "?";
}

const Bitset& Model::label(const std::string& name) const {
  auto it = labels.find(name);
  if (it == labels.end()) throw Error::internal("model has no label \"" + name + "\"");
  return it->second;
}

int Model::reward_index(const std::string& name) const {
  for (size_t i = 0; i < rewards.size(); ++i)
    if (rewards[i].name == name) return static_cast<int>(i);
  return -1;
}

void require_entries(uint64_t entries) {
  if (entries > SparseMatrix::kMaxEntries)
    throw Error::limit("limit reached: more than " + std::to_string(SparseMatrix::kMaxEntries) +
                       " transitions in one model");
}

void SparseMatrix::close_row() {
  require_entries(cols.size());
  row_start.push_back(static_cast<uint32_t>(cols.size()));
}

ModelBuilder::ModelBuilder(ModelType type) {
  m_.type = type;
  m_.matrix.group_start.clear();
}

void ModelBuilder::begin_state() {
  m_.matrix.group_start.push_back(static_cast<uint32_t>(m_.choice_action.size()));
}

void ModelBuilder::begin_choice(uint32_t action) {
  if (!m_.choice_action.empty()) m_.matrix.close_row();
  m_.choice_action.push_back(action);
}

void ModelBuilder::add(uint32_t successor, double prob) {
  m_.matrix.cols.push_back(successor);
  m_.matrix.vals.push_back(prob);
}

Model ModelBuilder::finish(std::vector<uint32_t> initial_states) {
  if (!m_.choice_action.empty()) m_.matrix.close_row();
  m_.matrix.group_start.push_back(static_cast<uint32_t>(m_.choice_action.size()));
  uint32_t n = m_.matrix.num_states();
  m_.initial_states = std::move(initial_states);
  Bitset init(n);
  for (uint32_t s : m_.initial_states) init.set(s);
  m_.labels["init"] = init;
  Bitset deadlock(n);
  for (uint32_t s = 0; s < n; ++s)
    if (m_.matrix.num_choices(s) == 0) deadlock.set(s);
  m_.labels["deadlock"] = deadlock;
  return std::move(m_);
}

std::vector<std::string> validate(const Model& m, double tolerance) {
  std::vector<std::string> problems;
  const auto& mx = m.matrix;
  for (uint32_t s = 0; s < mx.num_states(); ++s) {
    if (m.type == ModelType::Dtmc && mx.num_choices(s) != 1)
      problems.push_back("state " + std::to_string(s) + " of a DTMC has " +
                         std::to_string(mx.num_choices(s)) + " choices");
    for (uint32_t r = mx.first_row(s); r < mx.end_row(s); ++r) {
      double sum = 0;
      for (double p : mx.row_vals(r)) sum += p;
      if (std::fabs(sum - 1.0) > tolerance)
        problems.push_back("choice " + std::to_string(r) + " of state " + std::to_string(s) +
                           " sums to " + std::to_string(sum));
    }
  }
  return problems;
}

}  // namespace recur::model
