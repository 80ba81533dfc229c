#include "serve/pages.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/xml_text.h"
#include "report/markdown_table.h"

namespace erl2d::serve {
namespace {

std::string h(const std::string& s) { return xml_escape(s); }

constexpr const char* kStyle = R"(
body{font-family:"DejaVu Sans",sans-serif;margin:0;color:#1b1f24;background:#fafbfc}
header{background:#24324a;color:#fff;padding:10px 24px;display:flex;gap:18px;align-items:baseline}
header a{color:#fff;text-decoration:none;font-weight:bold}
header .live{margin-left:auto;font-size:13px;opacity:.85}
main,section{padding:4px 24px}
h1{font-size:22px}h2{font-size:18px;margin-top:26px}
table{border-collapse:collapse;margin:8px 0;font-size:14px;background:#fff}
th,td{border:1px solid #d0d7de;padding:4px 8px;text-align:left;vertical-align:top}
th{background:#eef1f5}
code{background:#eef1f5;padding:1px 4px;border-radius:3px;font-size:13px}
.state{font-weight:bold;padding:1px 6px;border-radius:3px;color:#fff}
.running{background:#1f7a3a}.complete{background:#3559a8}.stopped{background:#8a6d00}.killed{background:#b03a2e}
.failed{background:#b03a2e}.not-started{background:#6b7280}.unreadable{background:#b03a2e}
.figures{display:flex;flex-wrap:wrap;gap:12px}.figures figure{margin:0;background:#fff;border:1px solid #d0d7de;padding:6px}
.figures img{width:560px;height:auto}.figures figcaption{font-size:12px}
.wide img{max-width:100%;height:auto;background:#fff;border:1px solid #d0d7de}
.error{color:#b03a2e;white-space:pre-wrap}
.note{color:#555;font-size:13px}
button{font-size:12px}
)";

// Replaces the element marked data-live with a fresh copy of its part whenever the catalogue's
// version changes: told by an event stream (/events), or by polling /state every second when the
// server has no stream left (503) or the browser has no EventSource.
constexpr const char* kScript = R"(
(function(){
  const live = document.querySelector('[data-live]');
  const badge = document.getElementById('live-state');
  if (!live) return;
  let version = Number(live.dataset.version), busy = false, again = false, polling = false;
  function wire() {
    document.querySelectorAll('[data-replay]').forEach(function(b){ b.onclick = function(){ replay(b.dataset.replay, b.dataset.label); }; });
  }
  function refresh() {
    if (busy) { again = true; return; }
    busy = true;
    fetch(live.dataset.live, {cache: 'no-store'}).then(function(r){ return r.ok ? r.text() : Promise.reject(r.status); })
      .then(function(t){ live.innerHTML = t; wire(); })
      .catch(function(){})
      .finally(function(){ busy = false; if (again) { again = false; refresh(); } });
  }
  function seen(v) { if (v !== version) { version = v; refresh(); } }
  function poll() {
    if (polling) return;
    polling = true;
    badge.textContent = 'live (polling every second)';
    setInterval(function(){
      fetch('/state', {cache: 'no-store'}).then(function(r){ return r.json(); }).then(function(s){ seen(s.version); }).catch(function(){});
    }, 1000);
  }
  if (window.EventSource) {
    const es = new EventSource('/events');
    let opened = false;
    es.addEventListener('change', function(e){ seen(Number(e.data)); });
    es.onopen = function(){ opened = true; badge.textContent = 'live'; };
    es.onerror = function(){ if (!opened || es.readyState === EventSource.CLOSED) { es.close(); poll(); } };
  } else {
    poll();
  }
  function replay(url, label) {
    const box = document.getElementById('replay');
    if (!box) return;
    box.textContent = 'replaying ' + label + ' from its snapshot...';
    function ask() {
      fetch(url, {cache: 'no-store'}).then(function(r){
        if (r.status === 202) { r.text().then(function(t){ box.textContent = t; }); setTimeout(ask, 1000); return; }
        if (!r.ok) { r.text().then(function(t){ box.textContent = t; box.className = 'error'; }); return; }
        const check = r.headers.get('X-Erl2d-Replay-Check') || '';
        box.className = 'wide';
        box.innerHTML = '';
        const img = document.createElement('img');
        img.src = url; img.alt = 'replay of ' + label;
        const p = document.createElement('p');
        p.textContent = label + ': ' + check;
        box.appendChild(p); box.appendChild(img);
      });
    }
    ask();
  }
  wire();
})();
)";

std::string page(const std::string& title, const std::string& body) {
  return fmt::format(
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{} - erl2d serve</title>"
      "<link rel=\"stylesheet\" href=\"/app.css\"></head>\n<body><header><a href=\"/\">erl2d serve</a><a href=\"/\">runs</a>"
      "<a href=\"/compare\">comparison</a><span class=\"live\" id=\"live-state\">read-only</span></header>\n{}\n"
      "<script src=\"/app.js\"></script></body></html>\n",
      h(title), body);
}

std::string live_block(const std::string& url, std::uint64_t version, const std::string& inner) {
  return fmt::format("<main data-live=\"{}\" data-version=\"{}\">{}</main>", url, version, inner);
}

std::string state_badge(TrialState s) {
  std::string cls = state_name(s);
  std::replace(cls.begin(), cls.end(), ' ', '-');
  return fmt::format("<span class=\"state {}\">{}</span>", cls, state_name(s));
}

std::string duration_text(double s) {
  if (s < 0) return "";
  if (s < 90) return fmt::format("{:.0f} s", s);
  if (s < 5400) return fmt::format("{:.0f} min", s / 60);
  return fmt::format("{:.1f} h", s / 3600);
}

std::string trial_url(const TrialView& t) { return fmt::format("/trial/{}/{}", t.run, t.trial); }

std::string number(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  return fmt::format("{:.{}f}", v, decimals);
}

std::string figure_block(const std::string& base, const std::vector<std::string>& names, std::uint64_t version,
                         bool downloads) {
  std::string out = "<div class=\"figures\">";
  for (const std::string& n : names) {
    out += fmt::format("<figure><img src=\"{}/{}.svg?v={}\" alt=\"{}\">", base, n, version, n);
    if (downloads)
      out += fmt::format("<figcaption>{0}: <a href=\"{1}/{0}.svg\">SVG</a> <a href=\"{1}/{0}.png\">PNG</a> "
                         "<a href=\"{1}/{0}.pdf\">PDF</a></figcaption>",
                         n, base);
    out += "</figure>";
  }
  return out + "</div>";
}

}  // namespace

const char* page_script() { return kScript; }
const char* page_style() { return kStyle; }

std::string markdown_tables_html(const std::string& markdown) {
  std::istringstream in(markdown);
  std::string line, out;
  bool in_table = false, header = false;
  auto cells = [](const std::string& l) {
    std::vector<std::string> c;
    std::string cur;
    for (std::size_t i = 1; i < l.size(); ++i) {
      if (l[i] == '|') {
        const auto b = cur.find_first_not_of(' '), e = cur.find_last_not_of(' ');
        c.push_back(b == std::string::npos ? "" : cur.substr(b, e - b + 1));
        cur.clear();
      } else {
        cur += l[i];
      }
    }
    return c;
  };
  while (std::getline(in, line)) {
    const bool row = !line.empty() && line.front() == '|';
    if (!row && in_table) {
      out += "</table>\n";
      in_table = false;
    }
    if (!row) {
      if (!line.empty()) out += fmt::format("<p class=\"note\">{}</p>\n", h(line));
      continue;
    }
    if (!in_table) {
      out += "<table>";
      in_table = true;
      header = true;
    }
    if (line.find("---") != std::string::npos && line.find_first_not_of("|-: ") == std::string::npos) continue;
    out += "<tr>";
    for (const std::string& c : cells(line)) out += (header ? "<th>" : "<td>") + h(c) + (header ? "</th>" : "</td>");
    out += "</tr>";
    header = false;
  }
  if (in_table) out += "</table>\n";
  return out;
}

std::string overview_live(const CatalogState& state) {
  std::string out = "<h1>Runs</h1>";
  if (state.runs.empty()) out += "<p>No run folders.</p>";
  for (const RunView& r : state.runs) {
    out += fmt::format("<h2>{}{}</h2>", h(r.dir), r.label.empty() ? "" : fmt::format(" (label {})", h(r.label)));
    if (!r.error.empty()) {
      out += fmt::format("<p class=\"error\">{}</p>", h(r.error));
      continue;
    }
    out += fmt::format("<p>config <code>{}</code>, method <b>{}</b>, {} trial{}</p>", h(r.config), h(r.method),
                       r.trials.size(), r.trials.size() == 1 ? "" : "s");
    if (!r.resume.empty()) out += fmt::format("<p>Continue every unfinished trial: <code>{}</code></p>", h(r.resume));
    out += "<table><tr><th>trial</th><th>state</th><th>generations</th><th>best fitness (m)</th><th>ETA</th>"
           "<th>details</th></tr>";
    for (const TrialView& t : r.trials) {
      std::string best = "-";
      if (t.table && t.table->generations > 0) {
        double top = -INFINITY;
        for (const auto& row : t.table->rows)
          if (row.generation == t.table->generations - 1 && row.fitness > top) top = row.fitness;
        best = number(top, 2);
      }
      out += fmt::format("<tr><td><a href=\"{}\">trial {}</a></td><td>{}</td><td>{} of {}</td><td>{}</td><td>{}</td>"
                         "<td>{}{}</td></tr>",
                         trial_url(t), t.trial, state_badge(t.state), t.generations_done(), t.planned(), best,
                         duration_text(t.eta_s), h(t.detail),
                         t.resume.empty() ? "" : fmt::format("<br><code>{}</code>", h(t.resume)));
    }
    out += "</table>";
  }
  out += fmt::format("<p class=\"note\">catalogue version {}</p>", state.version);
  return out;
}

std::string overview_page(const CatalogState& state) {
  return page("runs", live_block("/live/overview", state.version, overview_live(state)));
}

std::string trial_live(const CatalogState& state, const TrialView& t) {
  std::string out = fmt::format("<h1>Trial {} of {}</h1>", t.trial, h(t.dir));
  out += fmt::format("<p>{} <span id=\"generations-done\">{}</span> of {} generations{}; {}</p>", state_badge(t.state),
                     t.generations_done(), t.planned(),
                     t.eta_s >= 0 ? fmt::format(" (about {} left)", duration_text(t.eta_s)) : "", h(t.detail));
  if (!t.resume.empty()) out += fmt::format("<p>Continue it: <code>{}</code></p>", h(t.resume));
  if (!t.table) return out;
  const report::TrialTable& table = *t.table;
  out += fmt::format("<p>method <b>{}</b>, seed <code>{}</code>, config hash <code>{}</code>, population {}{}</p>",
                     h(table.manifest.method), h(table.manifest.seed), h(table.manifest.config_hash),
                     table.manifest.population,
                     table.manifest.terrain.empty() ? "" : fmt::format(", ground {}", h(table.manifest.terrain)));
  for (const std::string& n : table.notes) out += fmt::format("<p class=\"note\">{}</p>", h(n));
  if (table.generations == 0) return out + "<p>No generation finished yet.</p>";
  const Figures f = trial_figures(t);
  if (!f.error.empty()) out += fmt::format("<p class=\"error\">{}</p>", h(f.error));
  const std::string base = trial_url(t);
  out += "<h2>Curves</h2>" + figure_block(base, figure_names(f), state.version, false);
  const int last = table.generations - 1;
  out += fmt::format("<h2>Generation {} (the newest)</h2><div class=\"figures\"><figure><img src=\"{}/sheet/{}.svg?v={}\" "
                     "alt=\"contact sheet\"><figcaption>every body of generation {}, the best framed</figcaption></figure>"
                     "<figure><img src=\"{}/best.svg?v={}\" alt=\"best body\"><figcaption>the best body so far"
                     "</figcaption></figure></div>",
                     last, base, last, state.version, last, base, state.version);
  out += "<h2>Generations</h2><table><tr><th>generation</th><th>best</th><th>fitness (m)</th><th>return</th>"
         "<th>segments</th><th>population mean fitness (m)</th><th></th></tr>";
  const std::vector<GenerationBest> bests = generation_bests(table);
  for (auto it = bests.rbegin(); it != bests.rend(); ++it) {
    const runfolder::GenerationRow& b = it->best;
    out += fmt::format("<tr><td>{}</td><td>#{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td><button "
                       "data-replay=\"{}/replay/{}.svg\" data-label=\"generation {} best #{}\">replay</button></td></tr>",
                       b.generation, b.individual, number(b.fitness, 3), number(b.last_return, 1), b.segments,
                       number(it->mean_fitness, 3), base, b.generation, b.generation, b.individual);
  }
  out += "</table>";
  out += fmt::format("<p>Files: <a href=\"{0}/file/generations.csv\">generations.csv</a> "
                     "<a href=\"{0}/file/episodes.csv\">episodes.csv</a> <a href=\"{0}/file/timing.csv\">timing.csv</a> "
                     "<a href=\"{0}/file/manifest.json\">manifest.json</a> <a href=\"{0}/file/config.toml\">config.toml</a></p>",
                     base);
  return out;
}

std::string trial_page(const CatalogState& state, const TrialView& t) {
  const std::string body =
      live_block(fmt::format("/live/trial/{}/{}", t.run, t.trial), state.version, trial_live(state, t)) +
      "<section><h2>Replay</h2><p class=\"note\">A generation's best, recomputed from the snapshot of the start of "
      "that generation and checked bit for bit against generations.csv, as <code>erl2d replay</code> does: press "
      "replay in the table above.</p><div id=\"replay\"></div></section>";
  return page(fmt::format("trial {} of {}", t.trial, t.dir), body);
}

std::string compare_page(const CatalogState& state, const Figures& c) {
  std::string out = "<main><h1>Comparison</h1>";
  if (!c.summary) {
    out += fmt::format("<p class=\"error\">{}</p></main>", h(c.error));
    return page("comparison", out);
  }
  out += "<h2>Table 2.1: the final best agents</h2>" + markdown_tables_html(report::final_table_markdown(*c.summary));
  if (!c.summary->comparisons.empty())
    out += "<h2>Tests between the groups</h2>" + markdown_tables_html(report::comparison_table_markdown(*c.summary));
  for (const std::string& n : c.summary->notes) out += fmt::format("<p class=\"note\">note: {}</p>", h(n));
  out += "<h2>Figures</h2>" + figure_block("/compare", figure_names(c), state.version, true);
  out += "<p>Numbers: <a href=\"/compare/report_curves.csv\">report_curves.csv</a> "
         "<a href=\"/compare/report_table.csv\">report_table.csv</a></p></main>";
  return page("comparison", out);
}

std::string error_page(int status, const std::string& message) {
  return page(fmt::format("{}", status), fmt::format("<main><h1>{}</h1><p class=\"error\">{}</p></main>", status,
                                                     h(message)));
}

}  // namespace erl2d::serve
