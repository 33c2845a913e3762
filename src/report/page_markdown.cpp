// SPDX-License-Identifier: MIT
#include "report/page_markdown.h"

#include <fmt/format.h>

#include <map>

#include "report/reproduction.h"
#include "report/suite_content.h"

namespace auvplan::report {
namespace {

std::string md_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

// Markdown link targets: spaces and parentheses would end the target early.
std::string md_href(const std::string& href) {
  std::string out;
  for (const char c : href) {
    if (c == ' ')
      out += "%20";
    else if (c == '(')
      out += "%28";
    else if (c == ')')
      out += "%29";
    else
      out += c;
  }
  return out;
}

std::string cell_text(const PageCell& c) {
  std::string t = md_escape(c.text);
  if (t.empty()) return t;
  if (!c.href.empty()) t = fmt::format("[{}]({})", t, md_href(c.href));
  if (c.best) t = "**" + t + "**";
  if (c.paper && !c.header) t = "*" + t + "*";
  return t;
}

// Places the cells of `rows` on a grid, honouring rowspan and colspan. `fill_spans` repeats a
// cell's text over every grid position it covers; otherwise only its first position holds it.
std::vector<std::vector<std::string>> grid(const std::vector<std::vector<PageCell>>& rows,
                                           bool fill_spans, std::size_t& columns) {
  std::vector<std::vector<std::string>> g(rows.size());
  std::map<std::pair<std::size_t, std::size_t>, bool> taken;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::size_t c = 0;
    for (const auto& cell : rows[r]) {
      while (taken.count({r, c})) ++c;
      const std::string t = cell_text(cell);
      for (int dr = 0; dr < cell.rowspan; ++dr) {
        for (int dc = 0; dc < cell.colspan; ++dc) {
          const std::size_t rr = r + static_cast<std::size_t>(dr),
                            cc = c + static_cast<std::size_t>(dc);
          taken[{rr, cc}] = true;
          if (rr >= g.size()) continue;  // a rowspan running past the last row
          if (g[rr].size() <= cc) g[rr].resize(cc + 1);
          if (fill_spans || (dr == 0 && dc == 0)) g[rr][cc] = t;
        }
      }
      c += static_cast<std::size_t>(cell.colspan);
    }
  }
  for (const auto& row : g) columns = std::max(columns, row.size());
  return g;
}

std::string row_text(const std::vector<std::string>& cells, std::size_t columns) {
  std::string out = "|";
  for (std::size_t c = 0; c < columns; ++c)
    out += " " + (c < cells.size() ? cells[c] : std::string()) + " |";
  return out + "\n";
}

void facts(std::string& out, const PageFacts& f) {
  for (const auto& [k, v] : f) out += fmt::format("- **{}**: {}\n", k, v);
  out += "\n";
}

void figure_links(std::string& out, const std::vector<FigureRef>& figures) {
  for (const auto& f : figures) {
    out += fmt::format("- [{}]({}){}\n", md_escape(f.title), md_href(f.file),
                       f.exists ? "" : " (missing)");
  }
  out += "\n";
}

void file_links(std::string& out, const std::vector<std::string>& files) {
  if (files.empty()) return;
  std::string line = "Data files:";
  for (const auto& f : files) line += fmt::format(" [{}]({})", f, md_href(f));
  out += line + "\n\n";
}

}  // namespace

std::string markdown_table(const PageTable& table) {
  std::size_t columns = 0;
  const auto head = grid(table.head, true, columns);
  const auto body = grid(table.body, false, columns);
  std::vector<std::string> merged(columns);
  for (const auto& row : head) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      // A heading spanning two rows appears in both: keep it once.
      if (row[c].empty() || merged[c] == row[c]) continue;
      merged[c] += (merged[c].empty() ? "" : " ") + row[c];
    }
  }
  std::string out = row_text(merged, columns);
  out += "|";
  for (std::size_t c = 0; c < columns; ++c) out += "---|";
  out += "\n";
  for (const auto& row : body) out += row_text(row, columns);
  out += "\n";
  if (!table.note.empty()) out += table.note + "\n\n";
  return out;
}

std::string render_markdown_summary(const ReportModel& m) {
  std::string out = fmt::format("# {}\n\n", m.title);
  out += fmt::format(
      "auvplan {} (commit {}), made with `{}`. The HTML page index.html beside this file shows the "
      "same content with the figures inline.\n\n",
      m.tool_version, m.git_commit, m.command);
  if (const auto points = reproduction_points(m); !points.empty()) {
    out += fmt::format("## {}\n\n", reproduction_heading(m));
    for (const auto& p : points) out += fmt::format("- **{}**: {}\n", p.topic, p.text);
    out += "\n";
    const std::string_view doc = "docs/results.md";
    if (m.bench)
      out += fmt::format("{}{}\n\n",
                         m.results_doc_href.empty()
                             ? std::string(doc)
                             : fmt::format("[{}]({})", doc, md_href(m.results_doc_href)),
                         std::string_view(kReproductionDocText).substr(doc.size()));
  }
  if (!m.scenarios.empty()) {
    out += "## Summary\n\n";
    out += markdown_table(summary_table(m));
  }
  if (m.suite) {
    const SuiteReport& s = *m.suite;
    out += "## Benchmark suite\n\n" + suite_lede(s) + "\n\n";
    figure_links(out, s.figures);
    out += markdown_table(suite_scenarios_table(s));
    out += "### What makes each scenario hard\n\n";
    facts(out, suite_descriptions(s));
    out += "### Ranks over the suite\n\n";
    out += markdown_table(suite_ranks_table(s));
    out += fmt::format("### Every algorithm against {}, per scenario\n\n",
                       algorithm_display_name(s.analysis.baseline));
    out += markdown_table(suite_stats_table(s));
    file_links(out, s.files);
  }
  if (m.bench) {
    for (const std::string range : {"small", "wide"}) {
      const bool small = range == "small";
      out += fmt::format("## Table {}: benchmark functions, {} ranges\n\n", small ? 2 : 4, range);
      out += markdown_table(paper_table(*m.bench, range));
    }
    out += "## Figures 5–16: convergence on the benchmark functions\n\n";
    figure_links(out, m.bench->figures);
    file_links(out, m.bench->files);
  }
  if (m.ablation) {
    out += "## AMFA ablation\n\n";
    for (const std::string range : {"small", "wide"})
      out += markdown_table(ablation_table(*m.ablation, range));
    file_links(out, m.ablation->files);
  }
  const PageTable peers = peers_summary_table(m);
  if (!peers.body.empty() || m.pagmo_bench) {
    out += "## Peers: OMPL planners and pagmo2 optimizers\n\n";
    if (!peers.body.empty()) {
      out += std::string(kPeersLede) + "\n\n";
      out += markdown_table(peers);
      out += std::string(kPeersCaveat) + "\n\n";
    }
    if (m.pagmo_bench) {
      out += std::string(kPagmoLede) + "\n\n";
      for (const std::string range : {"small", "wide"})
        out += markdown_table(pagmo_table(*m.pagmo_bench, range));
      file_links(out, m.pagmo_bench->files);
    }
  }
  for (const auto& s : m.scenarios) {
    // The summary table links to "#sc-<id>"; Markdown viewers make their own heading anchors.
    out += fmt::format("<a id=\"sc-{}\"></a>\n\n## {}\n\n", s.id, s.title);
    if (!s.description.empty()) out += s.description + "\n\n";
    out += "### Result\n\n";
    facts(out, scenario_result_facts(s));
    out += "### Settings\n\n";
    facts(out, scenario_settings_facts(s));
    if (!s.record.result.runs.empty()) {
      out += fmt::format("### Per-algorithm statistics over {} run{}\n\n", s.record.request.runs,
                         s.record.request.runs == 1 ? "" : "s");
      out += markdown_table(algorithm_statistics_table(s));
      out += "### Shared metrics\n\n";
      out += markdown_table(shared_metrics_table(s));
    }
    out += "### Figures\n\n";
    figure_links(out, s.figures);
    out += "### Provenance\n\n";
    facts(out, scenario_provenance_facts(s));
    out += markdown_table(scenario_parameters_table(s));
    file_links(out, s.files);
  }
  out += "## Provenance\n\n";
  facts(out, {{"Tool", fmt::format("auvplan {}", m.tool_version)},
              {"Git commit", m.git_commit},
              {"Command", m.command}});
  return out;
}

}  // namespace auvplan::report
