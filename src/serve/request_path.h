#pragma once
// What a request to erl2d serve asks for, from its path alone (the URL's path, already
// percent-decoded once by the HTTP library). The page names runs and trials by their index among
// the folders `serve` was given and files by a fixed list of names, never by a path, so no request
// can name a file outside the run folders: a segment that is empty, "." or "..", or holds '/',
// '\', '%', a control byte or anything but [A-Za-z0-9._-], is no route (404).
//
//   /                                 overview of every run and trial
//   /compare                          Table 2.1, the tests and the curves of every group
//   /compare/FIGURE.svg|png|pdf        a report figure of every group (report_fitness, ...)
//   /compare/report_curves.csv|report_table.csv
//   /trial/R/T                        trial T of run R (R: the index of a folder given to serve)
//   /trial/R/T/FIGURE.svg             a figure of that trial alone
//   /trial/R/T/sheet/G.svg            generation G's contact sheet
//   /trial/R/T/best.svg               the best body so far
//   /trial/R/T/replay/G.svg           generation G's best, replayed and checked (queued)
//   /trial/R/T/file/NAME              a results file: generations.csv, episodes.csv, timing.csv,
//                                     manifest.json, config.toml
//   /live/overview, /live/trial/R/T   the parts of those pages that change, as HTML
//   /events                           Server-Sent Events: "change" whenever a folder changed
//   /state                            the catalogue's version (polling, when no event stream is left)
//   /app.js, /app.css                 the pages' script and style (a page runs no inline script)
#include <optional>
#include <string>
#include <string_view>

namespace erl2d::serve {

enum class Page {
  kOverview, kCompare, kCompareFile, kTrial, kTrialFigure, kSheet, kBestBody, kReplay, kTrialFile,
  kLiveOverview, kLiveTrial, kEvents, kState, kScript, kStyle
};

struct Route {
  Page page = Page::kOverview;
  int run = -1, trial = -1;  // kTrial... : indices (checked against the catalogue by the caller)
  int generation = -1;       // kSheet, kReplay
  std::string name;          // kCompareFile, kTrialFigure: the figure's stem; kTrialFile: the file
  std::string extension;     // kCompareFile, kTrialFigure: "svg", "png", "pdf" or "csv"
};

// The route of `path`, nullopt for anything else.
std::optional<Route> route_of(std::string_view path);

// The report figures a page may ask for (report_fitness, report_return, report_population,
// report_body_size, report_lineage, report_gait).
bool is_figure_name(std::string_view stem);

}  // namespace erl2d::serve
