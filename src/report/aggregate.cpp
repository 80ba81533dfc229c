#include "report/aggregate.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.h"
#include "report/method_order.h"
#include "runfolder/best_of_generation.h"
#include "runfolder/csv_cell.h"

namespace erl2d::report {
namespace {

// Does row r beat the current best b (runfolder's best-of-generation rule)?
bool beats(const TrialRow& r, const TrialRow& b) {
  return runfolder::fitter(r.fitness, r.individual, b.fitness, b.individual);
}

std::string join_ints(const std::vector<int>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s;
}

}  // namespace

std::vector<BestAgent> best_per_generation(const TrialTable& trial) {
  std::vector<BestAgent> out;
  const TrialRow* best = nullptr;
  auto flush = [&] {
    if (best)
      out.push_back({best->generation, static_cast<int>(best->individual), best->segments,
                     runfolder::decimal_double(best->fitness),  // the statistics read the file's decimals
                     best->last_return, best->gait});
  };
  for (const TrialRow& r : trial.rows) {
    if (best && r.generation != best->generation) {
      flush();
      best = nullptr;
    }
    if (!best || beats(r, *best)) best = &r;
  }
  flush();
  return out;
}

Summary aggregate(std::vector<TrialTable> trials) {
  Summary s;
  std::map<std::string, std::vector<TrialTable*>> by_method;
  for (TrialTable& t : trials) {
    for (std::string& n : t.notes) s.notes.push_back(std::move(n));
    if (t.generations == 0) {
      s.notes.push_back(fmt::format("{}: trial {} of {} has no finished generation yet; left out", t.folder,
                                    t.manifest.trial, t.manifest.method));
      continue;
    }
    by_method[t.label.empty() ? t.manifest.method : t.label].push_back(&t);
  }
  if (by_method.empty()) throw InputError("no trial has a finished generation: nothing to report");
  // Trials of one method from different configs or builds are averaged only with a warning.
  for (const auto& [method, ts] : by_method)
    for (const TrialTable* t : ts) {
      const Manifest& a = ts.front()->manifest;
      if (t->manifest.config_hash != a.config_hash)
        s.notes.push_back(fmt::format("{}: method {} mixes configs: config hash {} here, {} in {}", t->folder, method,
                                      t->manifest.config_hash, a.config_hash, ts.front()->folder));
      if (t->manifest.build != a.build)
        s.notes.push_back(fmt::format("{}: method {} mixes builds: \"{}\" here, \"{}\" in {}", t->folder, method,
                                      t->manifest.build, a.build, ts.front()->folder));
    }

  std::vector<std::string> order;
  for (const auto& [m, _] : by_method) order.push_back(m);
  std::sort(order.begin(), order.end(), method_before);

  for (const std::string& method : order) {
    std::vector<TrialTable*>& ts = by_method[method];
    std::stable_sort(ts.begin(), ts.end(),
                     [](const TrialTable* a, const TrialTable* b) { return a->manifest.trial < b->manifest.trial; });
    MethodSummary ms;
    ms.method = method;
    ms.kind = ts.front()->manifest.method;
    const std::string group = ts.front()->label.empty() || ts.front()->label == ms.kind
                                  ? fmt::format("method {}", ms.kind)
                                  : fmt::format("label {} (method {})", method, ms.kind);
    ms.common_generations = ts.front()->generations;
    std::vector<std::vector<BestAgent>> bests;
    for (std::size_t i = 0; i < ts.size(); ++i) {
      const TrialTable& t = *ts[i];
      if (t.manifest.method != ms.kind)
        throw InputError(fmt::format("label {} holds trials of two methods: {} in {}, {} in {}; give each its own "
                                     "--label",
                                     method, ms.kind, ts.front()->folder, t.manifest.method, t.folder));
      if (i > 0 && ts[i - 1]->manifest.trial == t.manifest.trial)
        throw InputError(fmt::format("trial {} of {} appears twice: {} and {}", t.manifest.trial, group,
                                     ts[i - 1]->folder, t.folder));
      ms.trials.push_back(t.manifest.trial);
      ms.seeds.push_back(t.manifest.seed);
      if (!t.manifest.complete) ms.incomplete.push_back(t.manifest.trial);
      ms.common_generations = std::min(ms.common_generations, t.generations);
      ms.longest_generations = std::max(ms.longest_generations, t.generations);
      bests.push_back(best_per_generation(t));
    }
    for (int g = 0; g < ms.longest_generations; ++g) {
      std::vector<double> fit, ret;  // in trial order: the fixed summation order
      for (const auto& b : bests) {
        if (g >= static_cast<int>(b.size())) continue;
        fit.push_back(b[static_cast<std::size_t>(g)].fitness);
        ret.push_back(b[static_cast<std::size_t>(g)].last_return);
      }
      GenerationStats gs;
      gs.generation = g;
      gs.trials = static_cast<int>(fit.size());
      gs.fitness = mean_std(fit);
      gs.last_return = mean_std(ret);
      ms.curve.push_back(gs);
    }
    for (const auto& b : bests) ms.finals.push_back(b[static_cast<std::size_t>(ms.common_generations - 1)]);
    ms.bests = bests;
    if (ms.common_generations != ms.longest_generations) {
      std::vector<int> short_ones;
      for (const TrialTable* t : ts)
        if (t->generations == ms.common_generations) short_ones.push_back(t->manifest.trial);
      s.notes.push_back(fmt::format(
          "{}: trials differ in length ({} to {} generations); final values are at generation {}, the last every "
          "trial reached (shortest: trial {}); later points of the curves average fewer trials",
          method, ms.common_generations, ms.longest_generations, ms.common_generations - 1, join_ints(short_ones)));
    }
    std::size_t failed_rows = 0, rows = 0;  // evaluations, and those that failed (NaN fitness)
    for (const TrialTable* t : ts)
      for (const TrialRow& r : t->rows) {
        ++rows;
        failed_rows += std::isnan(r.fitness) ? 1 : 0;
      }
    if (failed_rows > 0)
      s.notes.push_back(fmt::format("{}: {} of {} evaluations failed with a NaN or infinity and rank last (why and "
                                    "where: failures.csv in each trial folder)",
                                    method, failed_rows, rows));
    for (std::size_t i = 0; i < ts.size(); ++i) {
      std::vector<int> failed;  // generations where every individual of this trial failed
      for (const BestAgent& b : bests[i])
        if (std::isnan(b.fitness) || std::isnan(b.last_return)) failed.push_back(b.generation);
      if (!failed.empty())
        s.notes.push_back(
            fmt::format("{}: in trial {} every individual failed (nan) in generation {}; the means "
                        "there are nan and the curves break",
                        method, ts[i]->manifest.trial, join_ints(failed)));
    }
    for (const TrialTable* t : ts)
      if (!t->manifest.complete)
        s.notes.push_back(fmt::format("{}: trial {} is still running or was stopped ({} of {} planned generations)",
                                      method, t->manifest.trial, t->generations, t->manifest.planned_generations));
    s.methods.push_back(std::move(ms));
  }
  for (std::size_t i = 0; i < s.methods.size(); ++i)
    for (std::size_t j = i + 1; j < s.methods.size(); ++j) {
      const MethodSummary &a = s.methods[i], &b = s.methods[j];
      std::vector<double> fa, fb, ra, rb;
      for (const BestAgent& x : a.finals) fa.push_back(x.fitness), ra.push_back(x.last_return);
      for (const BestAgent& x : b.finals) fb.push_back(x.fitness), rb.push_back(x.last_return);
      auto has_nan = [](const std::vector<double>& v) { return std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); }); };
      if (has_nan(fa) || has_nan(fb) || has_nan(ra) || has_nan(rb)) {
        s.notes.push_back(fmt::format("{} vs {}: not compared: a trial's final best agent is nan", a.method, b.method));
        continue;
      }
      MethodComparison c{a.method, b.method, two_sample_test(fa, fb), two_sample_test(ra, rb), {}, {}};
      if (a.trials == b.trials && a.seeds == b.seeds && a.trials.size() >= 2) {
        c.paired_fitness = paired_test(fa, fb);
        c.paired_return = paired_test(ra, rb);
      }
      s.comparisons.push_back(std::move(c));
    }
  return s;
}

}  // namespace erl2d::report
