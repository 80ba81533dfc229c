#pragma once
// The HTML of erl2d serve's pages, built in (no file, no network): the overview of every run and
// trial, a trial's page, the comparison of every group. Each page holds a live part that the
// page's script replaces when the catalogue changes (an event stream, or polling when none is
// left), so a new generation appears without a reload. Every name that comes from a run folder
// (folders, labels, methods, configs, host names, error messages) is escaped: a config named
// <script>...</script> shows as that text.
#include <string>

#include "serve/catalog.h"
#include "serve/comparison.h"

namespace erl2d::serve {

std::string overview_page(const CatalogState& state);
std::string overview_live(const CatalogState& state);

std::string trial_page(const CatalogState& state, const TrialView& trial);
std::string trial_live(const CatalogState& state, const TrialView& trial);

std::string compare_page(const CatalogState& state, const Figures& comparison);

// The script and the style every page loads (/app.js, /app.css).
const char* page_script();
const char* page_style();

// A page for an error status ("404 not found: ...").
std::string error_page(int status, const std::string& message);

// Markdown tables (as report/markdown_table.h writes them) as HTML tables; other lines as
// paragraphs. Cells are escaped.
std::string markdown_tables_html(const std::string& markdown);

}  // namespace erl2d::serve
