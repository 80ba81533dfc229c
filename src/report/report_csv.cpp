#include "report/report_csv.h"

#include <fmt/format.h>

#include <cmath>

#include "runfolder/csv_cell.h"

namespace erl2d::report {
namespace {

// A label as a CSV field: quoted only when it needs to be.
std::string field(const std::string& text) {
  return text.find_first_of(",\"\r\n") == std::string::npos ? text : runfolder::csv_quoted(text);
}

std::string number(double v) { return std::isnan(v) ? "nan" : fmt::format("{}", v); }

// mean,std,n,min,max
std::string stats(const MeanStd& s) {
  return fmt::format("{},{},{},{},{}", number(s.mean), number(s.std), s.n, number(s.min), number(s.max));
}

// The gait rows after HEAD ("label,generation" or "label,method,trials,generations"), in the
// columns' order of runfolder/gait_cells.h.
std::string gait_rows(const std::string& head, const GaitStats& g) {
  return fmt::format("{0},torso_height,{1}\n{0},torso_contact,{2}\n{0},upright,{3}\n{0},falls,{4}\n{0},terminations,{5}\n",
                     head, stats(g.torso_height), stats(g.torso_contact), stats(g.upright), stats(g.falls),
                     stats(g.terminations));
}

}  // namespace

std::string curves_csv(const Summary& summary, const GaitSummary& gait) {
  std::string out = "label,generation,quantity,mean,std,n,min,max\n";
  for (const MethodSummary& m : summary.methods)
    for (const GenerationStats& g : m.curve) {
      const std::string label = field(m.method);
      out += fmt::format("{},{},fitness,{}\n", label, g.generation, stats(g.fitness));
      out += fmt::format("{},{},last_return,{}\n", label, g.generation, stats(g.last_return));
      if (const MethodGait* mg = gait.find(m.method))
        out += gait_rows(fmt::format("{},{}", label, g.generation), mg->curve[static_cast<std::size_t>(g.generation)].stats);
    }
  return out;
}

std::string table_csv(const Summary& summary, const GaitSummary& gait) {
  std::string out = "label,method,trials,generations,quantity,mean,std,n,min,max\n";
  for (const MethodSummary& m : summary.methods) {
    const GenerationStats& f = m.final_stats();
    const std::string head = fmt::format("{},{},{},{}", field(m.method), field(m.kind),
                                         m.trials.size(), m.common_generations);
    out += fmt::format("{},fitness,{}\n", head, stats(f.fitness));
    out += fmt::format("{},last_return,{}\n", head, stats(f.last_return));
    if (const MethodGait* mg = gait.find(m.method)) out += gait_rows(head, mg->final);
  }
  return out;
}

}  // namespace erl2d::report
