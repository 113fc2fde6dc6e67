#pragma once
// Explicit probabilistic models as plain data (Storm's sparse models, PRISM's explicit engine).
//
// One struct serves DTMCs, MDPs and POMDPs: a DTMC is a model whose every state has exactly
// one choice, and a POMDP is an MDP plus an observation per state. Algorithms therefore need
// one code path with `num_choices(s) == 1` as the DTMC special case, and a DTMC can be
// handed to an MDP routine unchanged.
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "recur/base/bitset.h"
#include "recur/model/valuations.h"

namespace recur::model {

enum class ModelType { Dtmc, Mdp, Pomdp };

/// "dtmc", "mdp", "pomdp".
const char* model_type_name(ModelType t);

/// CSR matrix with row groups. Row group s holds the choices of state s; each row is one
/// choice's distribution over successor states (columns).
///
/// Row offsets are 32 bits: a matrix holds fewer than 2^32 entries (kMaxEntries), which at 12
/// bytes an entry is 48 GiB, beyond what an explicit model of this engine fits in; 8-byte
/// offsets were a quarter of a DTMC's matrix (crowds, nand: 1.5-3 entries per row).
struct SparseMatrix {
  static constexpr uint64_t kMaxEntries = UINT32_MAX;
  std::vector<uint32_t> group_start{0};  // size num_states + 1
  std::vector<uint32_t> row_start{0};    // size num_rows + 1
  std::vector<uint32_t> cols;            // successor state per entry
  std::vector<double> vals;              // probability per entry

  uint32_t num_states() const { return static_cast<uint32_t>(group_start.size() - 1); }
  uint32_t num_rows() const { return static_cast<uint32_t>(row_start.size() - 1); }
  uint64_t num_entries() const { return cols.size(); }
  uint32_t first_row(uint32_t s) const { return group_start[s]; }
  uint32_t end_row(uint32_t s) const { return group_start[s + 1]; }
  uint32_t num_choices(uint32_t s) const { return group_start[s + 1] - group_start[s]; }
  std::span<const uint32_t> row_cols(uint32_t r) const {
    return {cols.data() + row_start[r], cols.data() + row_start[r + 1]};
  }
  std::span<const double> row_vals(uint32_t r) const {
    return {vals.data() + row_start[r], vals.data() + row_start[r + 1]};
  }
  /// Ends the row being appended (its entries are those after row_start.back());
  /// Error{Limit} when the matrix would hold more than kMaxEntries entries.
  void close_row();
};

/// Error{Limit} unless a matrix of `entries` entries fits kMaxEntries.
void require_entries(uint64_t entries);

/// A reward structure: a reward per state, and a reward per choice (row); either may be
/// empty, meaning zero everywhere.
struct RewardStructure {
  std::string name;  // "" when the structure is unnamed
  std::vector<double> state;
  std::vector<double> choice;
  bool has_state() const { return !state.empty(); }
  bool has_choice() const { return !choice.empty(); }
};

struct Model {
  ModelType type = ModelType::Dtmc;
  SparseMatrix matrix;
  std::vector<uint32_t> initial_states;

  /// Action names; index 0 is the unlabelled action "".
  std::vector<std::string> action_names{""};
  /// Per row: index into action_names; or empty, meaning 0 everywhere (built DTMCs keep none).
  std::vector<uint32_t> choice_action;

  /// State labels by name; always holds "init" and "deadlock".
  std::map<std::string, Bitset> labels;
  std::vector<RewardStructure> rewards;

  /// Variable values per state (bools as 0/1), bit-packed; may be empty (no states).
  std::vector<std::string> variable_names;
  std::vector<uint8_t> variable_is_bool;  // per variable (may be empty: all ints)
  Valuations valuations;

  /// POMDP only: observation id per state, and the observables' values per observation.
  std::vector<uint32_t> observation;
  uint32_t num_observations = 0;
  std::vector<std::string> observable_names;
  std::vector<int32_t> observation_valuations;  // num_observations x observable_names.size()

  uint32_t num_states() const { return matrix.num_states(); }
  uint32_t num_choices() const { return matrix.num_rows(); }
  uint64_t num_transitions() const { return matrix.num_entries(); }
  bool is_nondeterministic() const { return type != ModelType::Dtmc; }
  /// Whether every state has its variables' values (a model read from .tra files has none).
  bool has_valuations() const {
    return !variable_names.empty() && valuations.num_vars() == variable_names.size() &&
           valuations.num_states() == num_states();
  }
  int32_t value(uint32_t state, uint32_t var) const { return valuations.value(state, var); }
  /// The state set of label `name`; Error{Internal} if absent.
  const Bitset& label(const std::string& name) const;
  /// Index of reward structure `name`, or -1.
  int reward_index(const std::string& name) const;
};

/// Builds a Model row by row: for each state in order, call begin_state(), then for each
/// choice begin_choice(action) and add(successor, prob).
class ModelBuilder {
 public:
  explicit ModelBuilder(ModelType type);
  void begin_state();
  void begin_choice(uint32_t action = 0);
  void add(uint32_t successor, double prob);
  /// Finishes the matrix; `num_states` must equal the number of begin_state() calls.
  Model finish(std::vector<uint32_t> initial_states);

 private:
  Model m_;
};

/// Problems with a model's stochasticity or structure, as messages (empty if none).
std::vector<std::string> validate(const Model& m, double tolerance = 1e-6);

}  // namespace recur::model
