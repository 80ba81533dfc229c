#include "report/population.h"
#include "report/sample_stats.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include "report/aggregate.h"
#include "report/method_order.h"
#include "runfolder/csv_cell.h"

namespace erl2d::report {
namespace {


// Linear interpolation between order statistics (R's type 7, numpy's default); `v` sorted, non-empty.
double quantile(const std::vector<double>& v, double p) {
  const double h = static_cast<double>(v.size() - 1) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= v.size()) return v.back();
  return v[lo] + (h - static_cast<double>(lo)) * (v[lo + 1] - v[lo]);
}

MethodPopulation method_population(const std::string& method, const std::vector<const TrialTable*>& trials) {
  MethodPopulation m;
  m.method = method;
  m.kind = trials.empty() ? "" : trials.front()->manifest.method;
  m.trials = static_cast<int>(trials.size());
  int longest = 0;
  for (const TrialTable* t : trials) longest = std::max(longest, t->generations);
  for (int g = 0; g < longest; ++g) {
    PopulationPoint p;
    p.generation = g;
    std::vector<double> fit;
    double seg = 0, mot = 0;
    int all = 0;
    p.min_segments = std::numeric_limits<int>::max();
    for (const TrialTable* t : trials) {
      if (t->generations <= g) continue;
      ++p.trials;
      for (const TrialRow& r : t->rows) {
        if (r.generation != g) continue;
        ++all;
        seg += r.segments;
        mot += r.motors;
        p.min_segments = std::min(p.min_segments, r.segments);
        p.max_segments = std::max(p.max_segments, r.segments);
        if (std::isfinite(r.fitness)) fit.push_back(runfolder::decimal_double(r.fitness));
        else ++p.failed;
      }
    }
    std::sort(fit.begin(), fit.end());
    p.individuals = static_cast<int>(fit.size());
    p.q1 = fit.empty() ? kNaN : quantile(fit, 0.25);
    p.median = fit.empty() ? kNaN : quantile(fit, 0.5);
    p.q3 = fit.empty() ? kNaN : quantile(fit, 0.75);
    p.best = fit.empty() ? kNaN : fit.back();
    p.segments = all ? seg / all : kNaN;
    p.motors = all ? mot / all : kNaN;
    if (all == 0) p.min_segments = 0;
    m.curve.push_back(p);
  }
  return m;
}

Lineage lineage_of(const TrialTable& t, std::uint64_t final_id) {
  Lineage l;
  l.folder = t.folder;
  l.method = t.label.empty() ? t.manifest.method : t.label;
  l.trial = t.manifest.trial;
  l.generation = t.generations - 1;
  std::map<std::uint64_t, Ancestor> by_id;
  for (const TrialRow& r : t.rows) {
    Ancestor& a = by_id[r.individual];
    if (a.generations.empty()) {
      a.individual = r.individual;
      a.parent = r.parent;
      a.born = r.generation;
    }
    a.segments = r.segments;
    a.motors = r.motors;
    a.generations.push_back(r.generation);
    a.fitness.push_back(std::isfinite(r.fitness) ? runfolder::decimal_double(r.fitness) : kNaN);
  }
  std::vector<std::uint64_t> chain;
  for (std::int64_t id = static_cast<std::int64_t>(final_id); id >= 0 && chain.size() <= by_id.size();) {
    const auto it = by_id.find(static_cast<std::uint64_t>(id));
    if (it == by_id.end()) break;  // a parent from before the first generation read
    if (std::find(chain.begin(), chain.end(), it->first) != chain.end()) break;  // a cycle: not a lineage
    chain.push_back(it->first);
    id = it->second.parent;
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) l.ancestors.push_back(by_id[*it]);
  for (const TrialRow& r : t.rows) {
    if (std::find(chain.begin(), chain.end(), r.individual) != chain.end() || !std::isfinite(r.fitness)) continue;
    l.others_generation.push_back(r.generation);
    l.others_fitness.push_back(runfolder::decimal_double(r.fitness));
  }
  return l;
}

std::vector<std::vector<draw::Point>> runs(const std::vector<int>& gens, const std::vector<double>& values,
                                           const Axes& a) {
  std::vector<std::vector<draw::Point>> out(1);
  for (std::size_t i = 0; i < gens.size(); ++i) {
    if (std::isfinite(values[i])) out.back().push_back({a.X(gens[i]), a.Y(values[i])});
    else if (!out.back().empty()) out.emplace_back();
  }
  if (out.back().empty()) out.pop_back();
  return out;
}

int last_generation(const PopulationSummary& p) {
  int last = 0;
  for (const MethodPopulation& m : p.methods) last = std::max(last, static_cast<int>(m.curve.size()) - 1);
  return last;
}

std::vector<LegendGroup> method_groups(const PopulationSummary& p) {
  std::vector<LegendGroup> groups;
  for (const MethodPopulation& m : p.methods) groups.push_back({m.method, m.kind, static_cast<std::size_t>(m.trials)});
  return groups;
}

draw::Colour group_colour(const PopulationSummary& p, std::size_t i) {
  std::vector<std::string> names;
  for (const MethodPopulation& m : p.methods) names.push_back(m.method);
  return method_colour(p.methods[i].method, colour_index(names, i));
}

void draw_population(draw::Canvas& c, const PopulationSummary& p) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const MethodPopulation& m : p.methods)
    for (const PopulationPoint& g : m.curve)
      if (std::isfinite(g.q1)) {
        lo = std::min(lo, g.q1);
        hi = std::max(hi, g.best);
      }
  Axes a;
  a.x = nice_ticks(0, std::max(last_generation(p), 1), 8, 1, false);
  a.y = data_ticks(lo, hi);
  draw_axes(c, a,
            {"Population fitness per generation",
             "Every individual of every trial, pooled per generation. Solid: median; shaded: quartiles; dashed: best",
             generation_label(method_groups(p)), "Fitness: final torso x (m)"});
  clip_to_plot(c, a.area);
  for (int layer = 0; layer < 2; ++layer)
    for (std::size_t mi = 0; mi < p.methods.size(); ++mi) {
      const MethodPopulation& m = p.methods[mi];
      const draw::Colour colour = group_colour(p, mi);
      std::vector<int> gens;
      std::vector<double> q1, med, q3, best;
      for (const PopulationPoint& g : m.curve) {
        gens.push_back(g.generation);
        q1.push_back(g.q1);
        med.push_back(g.median);
        q3.push_back(g.q3);
        best.push_back(g.best);
      }
      if (layer == 0) {
        const auto upper = runs(gens, q3, a), lower = runs(gens, q1, a);
        for (std::size_t r = 0; r < upper.size() && r < lower.size(); ++r) fill_band(c, upper[r], lower[r], colour, 0.15);
      } else {
        for (const auto& r : runs(gens, best, a)) c.polyline(r, {colour, 1.6, {6, 4}});
        for (const auto& r : runs(gens, med, a)) {
          c.polyline(r, {colour, 2.2, {}, true});
          if (m.curve.size() <= 60)
            for (const draw::Point& pt : r) c.circle(pt, 2.4, {.fill = colour, .stroke = {}});
        }
      }
    }
  c.pop_clip();
  const double y = draw_method_legend(c, a.area, method_groups(p));
  const draw::Colour grey = draw::Colour::hex("#444444");
  draw_legend(c, a.area, y + 10,
              {{"median", grey, LegendRow::kLine}, {"quartiles (25-75 %)", grey, LegendRow::kBand},
               {"best individual", grey, LegendRow::kDashed}});
}

void draw_body_size(draw::Canvas& c, const PopulationSummary& p) {
  double hi = 1;
  for (const MethodPopulation& m : p.methods)
    for (const PopulationPoint& g : m.curve) hi = std::max({hi, static_cast<double>(g.max_segments), g.motors});
  Axes a;
  a.x = nice_ticks(0, std::max(last_generation(p), 1), 8, 1, false);
  a.y = nice_ticks(0, hi, 6, 1, true);
  draw_axes(c, a,
            {"Body size per generation",
             "Every individual of every trial, pooled per generation. Solid: mean segments; shaded: their range; dashed: "
             "mean motors",
             generation_label(method_groups(p)), "Body size (segments, motors)"});
  clip_to_plot(c, a.area);
  for (int layer = 0; layer < 2; ++layer)
    for (std::size_t mi = 0; mi < p.methods.size(); ++mi) {
      const MethodPopulation& m = p.methods[mi];
      const draw::Colour colour = group_colour(p, mi);
      std::vector<int> gens;
      std::vector<double> seg, mot, lo, up;
      for (const PopulationPoint& g : m.curve) {
        gens.push_back(g.generation);
        seg.push_back(g.segments);
        mot.push_back(g.motors);
        lo.push_back(std::isfinite(g.segments) ? g.min_segments : kNaN);
        up.push_back(std::isfinite(g.segments) ? g.max_segments : kNaN);
      }
      if (layer == 0) {
        const auto upper = runs(gens, up, a), lower = runs(gens, lo, a);
        for (std::size_t r = 0; r < upper.size() && r < lower.size(); ++r) fill_band(c, upper[r], lower[r], colour, 0.10);
      } else {
        for (const auto& r : runs(gens, mot, a)) c.polyline(r, {colour, 1.8, {6, 4}});
        for (const auto& r : runs(gens, seg, a)) c.polyline(r, {colour, 2.2, {}, true});
      }
    }
  c.pop_clip();
  const double y = draw_method_legend(c, a.area, method_groups(p));
  const draw::Colour grey = draw::Colour::hex("#444444");
  draw_legend(c, a.area, y + 10,
              {{"mean segments", grey, LegendRow::kLine}, {"segments min-max", grey, LegendRow::kBand},
               {"mean motors", grey, LegendRow::kDashed}});
}

// The colours of the ancestors the legend lists (the newest kListed), all distinct; older ones are
// drawn in grey, unlabelled (the legend says how many).
constexpr std::size_t kListed = 15;
const char* const kLineageColours[kListed] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b",
                                              "#e377c2", "#17becf", "#bcbd22", "#d62728", "#393b79",
                                              "#637939", "#8c6d31", "#7b4173", "#3182bd", "#e6550d"};

void draw_lineage(draw::Canvas& c, const Lineage& l) {
  constexpr double kLabelSize = 10;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const double f : l.others_fitness) lo = std::min(lo, f), hi = std::max(hi, f);
  for (const Ancestor& an : l.ancestors)
    for (const double f : an.fitness)
      if (std::isfinite(f)) lo = std::min(lo, f), hi = std::max(hi, f);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  const Ancestor& final_best = l.ancestors.back();
  Axes a;
  a.x = nice_ticks(0, std::max(l.generation, 1), 8, 1, false);
  a.y = data_ticks(lo, hi);
  draw_axes(c, a,
            {"Lineage of the final best body",
             fmt::format("{} trial {}: individual {} and its ancestors ({}). Grey: every other individual of the trial",
                         l.method, l.trial, final_best.individual, l.ancestors.size() - 1),
             "Generation", "Fitness: final torso x (m)"});
  clip_to_plot(c, a.area);
  const draw::Colour cloud = draw::Colour::hex("#888888", 0.6);
  for (std::size_t i = 0; i < l.others_fitness.size(); ++i)
    c.circle({a.X(l.others_generation[i]), a.Y(l.others_fitness[i])}, 2.2, {.fill = cloud, .stroke = {}});
  // Births: a thin line from the parent's last evaluation before the child's first.
  for (std::size_t i = 1; i < l.ancestors.size(); ++i) {
    const Ancestor &parent = l.ancestors[i - 1], &child = l.ancestors[i];
    std::size_t k = parent.generations.size();
    while (k > 0 && parent.generations[k - 1] >= child.born) --k;
    if (k == 0 || !std::isfinite(parent.fitness[k - 1]) || !std::isfinite(child.fitness[0])) continue;
    c.line({a.X(parent.generations[k - 1]), a.Y(parent.fitness[k - 1])}, {a.X(child.born), a.Y(child.fitness[0])},
           {draw::Colour::hex("#555555"), 1, {3, 3}});
  }
  const std::size_t first = l.ancestors.size() > kListed ? l.ancestors.size() - kListed : 0;
  auto colour_of = [&](std::size_t i) {
    return i < first ? draw::Colour::hex("#4d4d4d") : draw::Colour::hex(kLineageColours[i - first]);
  };
  for (std::size_t i = 0; i < l.ancestors.size(); ++i) {
    const Ancestor& an = l.ancestors[i];
    const draw::Colour colour = colour_of(i);
    for (const auto& r : runs(an.generations, an.fitness, a)) {
      c.polyline(r, {colour, i < first ? 1.2 : 2.0, {}, true});
      for (const draw::Point& pt : r) c.circle(pt, i < first ? 1.8 : 2.6, {.fill = colour, .stroke = {}});
    }
  }
  // "#id" at each listed ancestor's birth, newest first (the final best gets the first choice of
  // place), where no other label is.
  std::vector<std::size_t> labelled;
  std::vector<draw::Point> anchors;
  std::vector<std::string> texts;
  for (std::size_t i = l.ancestors.size(); i-- > first;) {
    const Ancestor& an = l.ancestors[i];
    if (!std::isfinite(an.fitness[0])) continue;
    labelled.push_back(i);
    anchors.push_back({a.X(an.born), a.Y(an.fitness[0])});
    texts.push_back(fmt::format("#{}", an.individual));
  }
  const auto places = place_labels(anchors, texts, kLabelSize, a.area);
  for (std::size_t k = 0; k < labelled.size(); ++k)
    if (places[k]) c.text(*places[k], texts[k], {.size = kLabelSize, .colour = colour_of(labelled[k])});
  if (std::isfinite(final_best.fitness.back()))
    c.circle({a.X(final_best.generations.back()), a.Y(final_best.fitness.back())}, 5,
             {.fill = draw::Colour::hex("#ffd700"), .stroke = draw::Stroke{draw::Colour::hex("#000000"), 1.5}});
  c.pop_clip();

  std::vector<LegendRow> rows{{"Ancestors, oldest first", {}, LegendRow::kHeading}};
  if (first > 0) rows.push_back({fmt::format("({} older, grey)", first), {}, LegendRow::kText});
  for (std::size_t i = first; i < l.ancestors.size(); ++i) {
    const Ancestor& an = l.ancestors[i];
    double best = -std::numeric_limits<double>::infinity();
    for (const double f : an.fitness)
      if (std::isfinite(f)) best = std::max(best, f);
    rows.push_back({fmt::format("#{} g{}-{}, {}/{}, {}", an.individual, an.born, an.generations.back(), an.segments,
                                an.motors, std::isfinite(best) ? fmt::format("{:.1f}", best) : std::string("failed")),
                    colour_of(i), LegendRow::kDot});
  }
  const double y = draw_legend(c, a.area, a.area.top + 8, rows);
  draw_legend(c, a.area, y + 6,
              {{"#id g(born)-(last gen),", {}, LegendRow::kText},
               {"segments/motors, best (m)", {}, LegendRow::kText},
               {"the final best", draw::Colour::hex("#ffd700"), LegendRow::kDot}});
}

}  // namespace

PopulationSummary population_summary(const std::vector<TrialTable>& trials) {
  PopulationSummary s;
  std::map<std::string, std::vector<const TrialTable*>> by_method;
  for (const TrialTable& t : trials)
    if (t.generations > 0) by_method[t.label.empty() ? t.manifest.method : t.label].push_back(&t);
  std::vector<std::string> order;
  for (const auto& [m, _] : by_method) order.push_back(m);
  std::sort(order.begin(), order.end(), method_before);
  for (const std::string& m : order) s.methods.push_back(method_population(m, by_method[m]));
  // The best final body: each trial's best of its last generation, highest fitness over trials
  // (ties: the first in method order, then trial order).
  const TrialTable* where = nullptr;
  BestAgent chosen;
  for (const std::string& m : order) {
    std::vector<const TrialTable*> ts = by_method[m];
    std::stable_sort(ts.begin(), ts.end(),
                     [](const TrialTable* a, const TrialTable* b) { return a->manifest.trial < b->manifest.trial; });
    for (const TrialTable* t : ts) {
      const BestAgent b = best_per_generation(*t).back();
      if (std::isfinite(b.fitness) && (!where || b.fitness > chosen.fitness)) {
        where = t;
        chosen = b;
      }
    }
  }
  if (where) s.lineage = lineage_of(*where, static_cast<std::uint64_t>(chosen.individual));
  return s;
}

Figure population_figure(const PopulationSummary& p) {
  auto s = std::make_shared<const PopulationSummary>(p);
  return {"report_population", "Population fitness per generation", 900, 540,
          [s](draw::Canvas& c) { draw_population(c, *s); }};
}

Figure body_size_figure(const PopulationSummary& p) {
  auto s = std::make_shared<const PopulationSummary>(p);
  return {"report_body_size", "Body size per generation", 900, 540, [s](draw::Canvas& c) { draw_body_size(c, *s); }};
}

Figure lineage_figure(const PopulationSummary& p) {
  auto s = std::make_shared<const PopulationSummary>(p);
  return {"report_lineage", "Lineage of the final best body", 900, 540, [s](draw::Canvas& c) {
            if (s->lineage) {
              draw_lineage(c, *s->lineage);
            } else {
              c.text({450, 270}, "No trial has a final best body with a finite fitness.",
                     {.size = 15, .anchor = draw::Anchor::kMiddle, .colour = {}});
            }
          }};
}

}  // namespace erl2d::report
