#pragma once
// Design learning's hyperparameters: config section [design], read when
// experiment.design_learning = "reinforce" (exp/design_learning.h, docs/design-learning.md).
// Every key is omitted from a resolved config while at its default, so configs that never name
// the section keep their text and hash.
#include <concepts>
#include <type_traits>

#include "core/config_field.h"

namespace erl2d::exp {

struct DesignParams {
  double learning_rate = 0.2;       // step of the mean log factor per unit advantage (design.learning_rate); typical 0.05-0.5
  double std_learning_rate = 0.1;   // step of the log standard deviation (design.std_learning_rate)
  double init_std = 0.1;            // initial standard deviation of each log factor (design.init_std): about 10 % in size
  double min_std = 0.02;            // the standard deviation is kept in [min_std, max_std] (design.min_std)
  double max_std = 0.3;             // (design.max_std)
  double max_log_factor = 0.7;      // |mean log factor| at most this: factors within e^-0.7..e^0.7, 0.5-2 (design.max_log_factor)
  double baseline_decay = 0.8;      // the return baseline and its spread are running averages with this decay (design.baseline_decay)
  bool operator==(const DesignParams&) const = default;
};

// The keys of [design], in file order (core/config_field.h); all came after published configs.
template <class P, class V>
  requires std::same_as<std::remove_const_t<P>, DesignParams>
void visit_fields(P& p, V&& v) {
  v(FieldInfo{"learning_rate", "", true}, p.learning_rate);
  v(FieldInfo{"std_learning_rate", "", true}, p.std_learning_rate);
  v(FieldInfo{"init_std", "", true}, p.init_std);
  v(FieldInfo{"min_std", "", true}, p.min_std);
  v(FieldInfo{"max_std", "", true}, p.max_std);
  v(FieldInfo{"max_log_factor", "", true}, p.max_log_factor);
  v(FieldInfo{"baseline_decay", "", true}, p.baseline_decay);
}

// Throws InputError naming the config key of the first value out of range.
void validate(const DesignParams& p);

}  // namespace erl2d::exp
