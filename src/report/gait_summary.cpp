#include "report/gait_summary.h"

#include <fmt/format.h>

#include <cmath>

#include "report/figure.h"

namespace erl2d::report {

bool gait_measured(const runfolder::Gait& g) { return g.falls >= 0; }

GaitStats gait_stats(std::span<const runfolder::Gait> gaits) {
  std::vector<double> height, contact, upright, falls, terminations;
  for (const runfolder::Gait& g : gaits) {
    height.push_back(g.torso_height);
    contact.push_back(g.torso_contact);
    upright.push_back(g.upright);
    falls.push_back(g.falls);
    terminations.push_back(g.terminations);
  }
  return {mean_std(height), mean_std(contact), mean_std(upright), mean_std(falls), mean_std(terminations)};
}

const MethodGait* GaitSummary::find(const std::string& method) const {
  for (const MethodGait& m : methods)
    if (m.method == method) return &m;
  return nullptr;
}

GaitSummary gait_summary(const Summary& summary) {
  GaitSummary out;
  std::vector<std::string> names;
  for (const MethodSummary& m : summary.methods) names.push_back(m.method);
  for (std::size_t mi = 0; mi < summary.methods.size(); ++mi) {
    const MethodSummary& m = summary.methods[mi];
    MethodGait mg;
    mg.index = colour_index(names, mi);
    mg.method = m.method;
    mg.kind = m.kind;
    mg.group_trials = static_cast<int>(m.trials.size());
    mg.generations = m.common_generations;
    std::vector<runfolder::Gait> finals;
    // A best agent whose fitness is NaN (every individual of its generation failed) has no gait
    // to describe.
    auto described = [](const BestAgent& b) { return gait_measured(b.gait) && !std::isnan(b.fitness); };
    for (std::size_t i = 0; i < m.finals.size(); ++i)
      if (described(m.finals[i])) {
        mg.trials.push_back(m.trials[i]);
        mg.finals.push_back(m.finals[i]);
        finals.push_back(m.finals[i].gait);
      }
    if (mg.trials.empty()) {
      out.unmeasured.push_back(m.method);
      continue;
    }
    mg.final = gait_stats(finals);
    for (int g = 0; g < m.longest_generations; ++g) {
      std::vector<runfolder::Gait> at;  // in trial order, as the fitness curve
      for (const std::vector<BestAgent>& b : m.bests)
        if (g < static_cast<int>(b.size()) && described(b[static_cast<std::size_t>(g)]))
          at.push_back(b[static_cast<std::size_t>(g)].gait);
      mg.curve.push_back({g, gait_stats(at)});
    }
    if (mg.trials.size() != m.trials.size())
      out.notes.push_back(fmt::format("{}: gait measured in {} of {} trials (the others were made before erl2d "
                                      "measured gaits); the gait statistics are over those {}",
                                      m.method, mg.trials.size(), m.trials.size(), mg.trials.size()));
    out.methods.push_back(std::move(mg));
  }
  if (!out.methods.empty())
    for (const std::string& u : out.unmeasured)
      out.notes.push_back(fmt::format("{}: gait not measured (made before erl2d measured gaits); not in the gait "
                                      "table or figure",
                                      u));
  return out;
}

}  // namespace erl2d::report
