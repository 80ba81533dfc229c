#include "serve/request_path.h"

#include <charconv>
#include <vector>

namespace erl2d::serve {
namespace {

bool safe_segment(std::string_view s) {
  if (s.empty() || s == "." || s == "..") return false;
  for (const char c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
          c == '-'))
      return false;
  return true;
}

// A decimal index 0..1,000,000 written without sign or leading zeros.
std::optional<int> index_of(std::string_view s) {
  if (s.empty() || s.size() > 7 || (s.size() > 1 && s[0] == '0')) return std::nullopt;
  for (const char c : s)
    if (c < '0' || c > '9') return std::nullopt;
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || v > 1000000) return std::nullopt;
  return v;
}

// "NAME.EXT" -> {NAME, EXT}.
bool split_extension(std::string_view s, std::string& stem, std::string& ext) {
  const std::size_t dot = s.rfind('.');
  if (dot == std::string_view::npos || dot == 0) return false;
  stem = std::string(s.substr(0, dot));
  ext = std::string(s.substr(dot + 1));
  return true;
}

Route page_route(Page p) {
  Route r;
  r.page = p;
  return r;
}

}  // namespace

bool is_figure_name(std::string_view stem) {
  for (const char* f : {"report_fitness", "report_return", "report_population", "report_body_size", "report_lineage",
                        "report_gait"})
    if (stem == f) return true;
  return false;
}

std::optional<Route> route_of(std::string_view path) {
  if (path.empty() || path.front() != '/') return std::nullopt;
  std::vector<std::string_view> seg;
  if (path != "/") {
    std::string_view rest = path.substr(1);
    while (true) {
      const std::size_t slash = rest.find('/');
      seg.push_back(rest.substr(0, slash));
      if (slash == std::string_view::npos) break;
      rest = rest.substr(slash + 1);
    }
  }
  for (const std::string_view s : seg)
    if (!safe_segment(s)) return std::nullopt;
  Route r;
  const std::size_t n = seg.size();
  if (n == 0) return r;
  if (n == 1 && seg[0] == "compare") return page_route(Page::kCompare);
  if (n == 1 && seg[0] == "events") return page_route(Page::kEvents);
  if (n == 1 && seg[0] == "state") return page_route(Page::kState);
  if (n == 1 && seg[0] == "app.js") return page_route(Page::kScript);
  if (n == 1 && seg[0] == "app.css") return page_route(Page::kStyle);
  if (n == 2 && seg[0] == "live" && seg[1] == "overview") return page_route(Page::kLiveOverview);
  if (n == 2 && seg[0] == "compare") {
    r.page = Page::kCompareFile;
    if (!split_extension(seg[1], r.name, r.extension)) return std::nullopt;
    const bool figure = is_figure_name(r.name) && (r.extension == "svg" || r.extension == "png" || r.extension == "pdf");
    const bool table = (r.name == "report_curves" || r.name == "report_table") && r.extension == "csv";
    if (figure || table) return r;
    return std::nullopt;
  }
  const bool live = n >= 1 && seg[0] == "live";
  const std::size_t base = live ? 1 : 0;  // /live/trial/R/T
  if (n < base + 3 || seg[base] != "trial") return std::nullopt;
  const auto run = index_of(seg[base + 1]), trial = index_of(seg[base + 2]);
  if (!run || !trial) return std::nullopt;
  r.run = *run;
  r.trial = *trial;
  const std::size_t rest = n - base - 3;
  if (live) {
    if (rest != 0) return std::nullopt;
    r.page = Page::kLiveTrial;
    return r;
  }
  if (rest == 0) {
    r.page = Page::kTrial;
    return r;
  }
  const std::string_view a = seg[3];
  if (rest == 1 && a == "best.svg") {
    r.page = Page::kBestBody;
    return r;
  }
  if (rest == 1) {
    r.page = Page::kTrialFigure;
    if (!split_extension(a, r.name, r.extension) || !is_figure_name(r.name) || r.extension != "svg") return std::nullopt;
    return r;
  }
  if (rest == 2 && (a == "sheet" || a == "replay")) {
    std::string stem, ext;
    if (!split_extension(seg[4], stem, ext) || ext != "svg") return std::nullopt;
    const auto g = index_of(stem);
    if (!g) return std::nullopt;
    r.page = a == "sheet" ? Page::kSheet : Page::kReplay;
    r.generation = *g;
    return r;
  }
  if (rest == 2 && a == "file") {
    for (const char* f : {"generations.csv", "episodes.csv", "timing.csv", "manifest.json", "config.toml"})
      if (seg[4] == f) {
        r.page = Page::kTrialFile;
        r.name = f;
        return r;
      }
  }
  return std::nullopt;
}

}  // namespace erl2d::serve
