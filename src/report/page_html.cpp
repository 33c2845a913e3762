// SPDX-License-Identifier: MIT
#include "report/page_html.h"

#include <fmt/format.h>

#include "core/html.h"
#include "report/page_content.h"
#include "report/reproduction.h"
#include "report/suite_content.h"

namespace auvplan::report {
namespace {

// One stylesheet, inline: the page must open from a copied folder with no network.
constexpr const char* kCss = R"css(
:root { --fg: #1d2329; --muted: #5c6670; --line: #d5dbe1; --band: #f3f6f8; --accent: #0b5394;
        --ok: #1e7b34; --bad: #b3261e; }
* { box-sizing: border-box; }
body { margin: 0; color: var(--fg); background: #fff;
       font: 15px/1.5 "DejaVu Sans", "Segoe UI", Helvetica, Arial, sans-serif; }
header.top { background: #0d2b45; color: #fff; padding: 22px 32px 18px; }
header.top h1 { margin: 0 0 6px; font-size: 26px; font-weight: 600; }
header.top p { margin: 2px 0; color: #d7e3ee; }
header.top code { color: #fff; background: rgba(255,255,255,0.12); padding: 1px 5px; border-radius: 3px; }
.layout { display: flex; align-items: flex-start; max-width: 1500px; margin: 0 auto; }
nav.toc { position: sticky; top: 0; flex: 0 0 230px; padding: 20px 12px 20px 24px; font-size: 14px;
          max-height: 100vh; overflow-y: auto; }
nav.toc h2 { font-size: 13px; text-transform: uppercase; letter-spacing: 0.06em; color: var(--muted);
             margin: 0 0 8px; border: 0; padding: 0; }
nav.toc ol { margin: 0; padding-left: 18px; }
nav.toc li { margin: 3px 0; }
main { flex: 1 1 auto; min-width: 0; padding: 8px 32px 48px 16px; }
section { margin-top: 18px; }
h2 { font-size: 21px; margin: 26px 0 10px; padding-bottom: 4px; border-bottom: 2px solid var(--line); }
h3 { font-size: 16px; margin: 20px 0 8px; }
a { color: var(--accent); }
p.lede { color: var(--muted); margin: 4px 0 12px; max-width: 70em; }
table { border-collapse: collapse; margin: 6px 0 4px; font-size: 13.5px; }
th, td { border: 1px solid var(--line); padding: 4px 8px; vertical-align: top; text-align: left; }
thead th { background: #e8eef3; font-weight: 600; }
tbody th { background: var(--band); font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
td.paper, th.paper { color: var(--muted); font-style: italic; background: #fafbfc; }
td.best { font-weight: 700; }
td.ok, span.ok { color: var(--ok); font-weight: 600; }
td.bad, span.bad { color: var(--bad); font-weight: 600; }
span.badge { display: inline-block; padding: 1px 9px; border-radius: 10px; font-size: 13px;
             border: 1px solid currentColor; }
p.note { color: var(--muted); font-size: 13px; margin: 2px 0 12px; max-width: 70em; }
.scroll { overflow-x: auto; max-width: 100%; }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: 3px 14px; margin: 6px 0 10px;
           font-size: 14px; }
dl.facts dt { color: var(--muted); }
dl.facts dd { margin: 0; overflow-wrap: anywhere; }
.columns { display: grid; grid-template-columns: repeat(auto-fit, minmax(380px, 1fr)); gap: 0 32px; }
.figures { display: grid; grid-template-columns: repeat(auto-fill, minmax(330px, 1fr)); gap: 16px;
           margin: 8px 0 12px; align-items: start; }
.figures.pairs { grid-template-columns: repeat(2, minmax(0, 1fr)); }
@media (max-width: 1100px) { .figures.pairs { grid-template-columns: minmax(0, 1fr); } }
figure { margin: 0; border: 1px solid var(--line); border-radius: 4px; padding: 8px; background: #fff; }
figure img { display: block; width: 100%; height: auto; border: 0; }
figcaption { font-size: 13px; margin-top: 6px; color: var(--muted); }
figcaption strong { color: var(--fg); font-weight: 600; }
.missing { display: flex; align-items: center; justify-content: center; min-height: 120px;
           background: var(--band); color: var(--bad); font-size: 13px; }
details { margin: 10px 0; }
summary { cursor: pointer; color: var(--accent); font-weight: 600; }
pre { background: var(--band); border: 1px solid var(--line); padding: 10px; overflow-x: auto;
      font-size: 12.5px; line-height: 1.4; max-height: 420px; }
code { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 0.92em; }
ul.files { columns: 2 260px; margin: 4px 0; padding-left: 20px; font-size: 13.5px; }
footer { color: var(--muted); font-size: 13px; border-top: 1px solid var(--line); margin-top: 36px;
         padding-top: 10px; }
@media (max-width: 900px) { .layout { display: block; } nav.toc { position: static; max-height: none; } }
)css";

class Html {
 public:
  void raw(std::string_view s) { out_ += s; }
  void text(std::string_view s) { out_ += html_escape(s); }
  void element(std::string_view tag, std::string_view content, std::string_view attrs = {}) {
    out_ += fmt::format("<{}{}{}>{}</{}>", tag, attrs.empty() ? "" : " ", attrs,
                        html_escape(content), tag);
  }
  std::string& str() { return out_; }

 private:
  std::string out_;
};

std::string attr(std::string_view name, std::string_view value) {
  return fmt::format(" {}=\"{}\"", name, html_escape(value));
}

void write_cell(Html& h, const PageCell& c, bool in_head) {
  const bool th = c.header || in_head;
  std::string classes;
  auto add = [&](std::string_view cls) {
    if (!classes.empty()) classes += ' ';
    classes += cls;
  };
  if (c.numeric) add("num");
  if (c.best) add("best");
  if (c.paper) add("paper");
  if (!c.css.empty()) add(c.css);
  std::string a;
  if (!classes.empty()) a += attr("class", classes);
  if (c.rowspan > 1) a += fmt::format(" rowspan=\"{}\"", c.rowspan);
  if (c.colspan > 1) a += fmt::format(" colspan=\"{}\"", c.colspan);
  if (th && !in_head) a += " scope=\"row\"";
  if (th && in_head) a += c.colspan > 1 ? " scope=\"colgroup\"" : " scope=\"col\"";
  h.raw(fmt::format("<{}{}>", th ? "th" : "td", a));
  if (!c.href.empty()) {
    h.raw(fmt::format("<a href=\"{}\">",
                      c.href.starts_with("#") ? html_escape(c.href) : url_path(c.href)));
    h.text(c.text);
    h.raw("</a>");
  } else {
    h.text(c.text);
  }
  h.raw(th ? "</th>" : "</td>");
}

void write_table(Html& h, const PageTable& t) {
  if (!t.caption.empty()) h.element("h3", t.caption);
  h.raw("<div class=\"scroll\"><table");
  if (!t.id.empty()) h.raw(attr("id", t.id));
  h.raw(">\n");
  if (!t.head.empty()) {
    h.raw("<thead>\n");
    for (const auto& row : t.head) {
      h.raw("<tr>");
      for (const auto& c : row) write_cell(h, c, true);
      h.raw("</tr>\n");
    }
    h.raw("</thead>\n");
  }
  h.raw("<tbody>\n");
  for (const auto& row : t.body) {
    h.raw("<tr>");
    for (const auto& c : row) write_cell(h, c, false);
    h.raw("</tr>\n");
  }
  h.raw("</tbody>\n</table></div>\n");
  if (!t.note.empty()) h.element("p", t.note, "class=\"note\"");
  h.raw("\n");
}

void write_facts(Html& h, const PageFacts& facts) {
  h.raw("<dl class=\"facts\">\n");
  for (const auto& [k, v] : facts) {
    h.raw("<dt>");
    h.text(k);
    h.raw("</dt><dd>");
    h.text(v);
    h.raw("</dd>\n");
  }
  h.raw("</dl>\n");
}

// `pairs`: two per row (a scenario's four figures as a 2 × 2 block), else as many as fit.
void write_figures(Html& h, const std::vector<FigureRef>& figures, bool pairs) {
  h.raw(pairs ? "<div class=\"figures pairs\">\n" : "<div class=\"figures\">\n");
  for (const auto& f : figures) {
    h.raw("<figure>");
    if (f.exists) {
      // The full PNG scaled by CSS is the thumbnail; the link opens it at full size.
      h.raw(fmt::format(
          "<a href=\"{0}\"><img src=\"{0}\" width=\"{1}\" height=\"{2}\" alt=\"{3}\" "
          "loading=\"lazy\"></a>",
          url_path(f.file), f.width_px, f.height_px, html_escape(f.alt.empty() ? f.title : f.alt)));
    } else {
      h.raw("<div class=\"missing\">");
      h.text(fmt::format("missing: {}", f.file));
      h.raw("</div>");
    }
    h.raw("<figcaption><strong>");
    h.text(f.title);
    h.raw("</strong>");
    if (!f.caption.empty()) {
      h.raw(" ");
      h.text(f.caption);
    }
    h.raw(fmt::format(" <a href=\"{}\">", url_path(f.file)));
    h.text(f.file);
    h.raw("</a>");
    if (f.has_svg) {
      std::string svg = f.file.substr(0, f.file.size() - 4) + ".svg";
      h.raw(fmt::format(" (<a href=\"{}\">SVG</a>)", url_path(svg)));
    }
    h.raw("</figcaption></figure>\n");
  }
  h.raw("</div>\n");
}

void write_file_list(Html& h, const std::vector<std::string>& files) {
  if (files.empty()) return;
  h.raw("<ul class=\"files\">");
  for (const auto& f : files) {
    h.raw(fmt::format("<li><a href=\"{}\">", url_path(f)));
    h.text(f);
    h.raw("</a></li>");
  }
  h.raw("</ul>\n");
}

void write_scenario(Html& h, const ScenarioReport& s) {
  const auto& res = s.record.result;
  const auto [status, css] = status_badge(res.status);
  h.raw(fmt::format("<section id=\"sc-{}\" class=\"scenario\">\n", html_escape(s.id)));
  h.raw("<h2>");
  h.text(s.title);
  h.raw(fmt::format(" <span class=\"badge {}\">", css));
  h.text(status);
  h.raw("</span></h2>\n");
  if (!s.description.empty()) h.element("p", s.description, "class=\"lede\"");
  h.raw("<div class=\"columns\"><div>\n<h3>Result</h3>\n");
  write_facts(h, scenario_result_facts(s));
  h.raw("</div><div>\n<h3>Settings</h3>\n");
  write_facts(h, scenario_settings_facts(s));
  h.raw("</div></div>\n");
  if (!res.runs.empty()) {
    PageTable stats = algorithm_statistics_table(s);
    stats.caption = fmt::format("Per-algorithm statistics over {} run{}", s.record.request.runs,
                                s.record.request.runs == 1 ? "" : "s");
    write_table(h, stats);
    PageTable metrics = shared_metrics_table(s);
    metrics.caption = "Shared metrics (the same for every algorithm, ours and the peers')";
    write_table(h, metrics);
  }
  h.element("h3", "Figures");
  write_figures(h, s.figures, true);
  h.raw("<details><summary>Every run</summary>\n");
  write_table(h, runs_table(s));
  h.raw(
      "</details>\n<details><summary>Provenance, algorithm parameters and resolved "
      "scenario</summary>\n");
  write_facts(h, scenario_provenance_facts(s));
  write_table(h, scenario_parameters_table(s));
  h.raw("<pre><code>");
  h.text(s.record.provenance.scenario_yaml);
  h.raw("</code></pre>\n</details>\n");
  h.element("h3", "Data files");
  write_file_list(h, s.files);
  h.raw("</section>\n\n");
}

void write_suite(Html& h, const SuiteReport& s) {
  h.raw("<section id=\"suite\">\n<h2>Benchmark suite</h2>\n");
  h.element("p", suite_lede(s), "class=\"lede\"");
  write_figures(h, s.figures, false);
  write_table(h, suite_scenarios_table(s));
  h.raw("<details><summary>What makes each scenario hard</summary>\n");
  write_facts(h, suite_descriptions(s));
  h.raw("</details>\n");
  PageTable ranks = suite_ranks_table(s);
  ranks.caption = "Ranks over the suite";
  write_table(h, ranks);
  PageTable stats = suite_stats_table(s);
  stats.caption = fmt::format("Every algorithm against {}, per scenario",
                              algorithm_display_name(s.analysis.baseline));
  write_table(h, stats);
  h.element("h3", "Data files");
  write_file_list(h, s.files);
  h.raw("</section>\n\n");
}

// The "what reproduces and what does not" list, at the top of the page.
void write_reproduction(Html& h, const ReportModel& m,
                        const std::vector<ReproductionPoint>& points) {
  h.raw("<section id=\"reproduction\">\n<h2>");
  h.text(reproduction_heading(m));
  h.raw("</h2>\n<ul>\n");
  for (const auto& p : points) {
    h.raw("<li><strong>");
    h.text(p.topic);
    h.raw("</strong>: ");
    h.text(p.text);
    h.raw("</li>\n");
  }
  h.raw("</ul>\n");
  if (m.bench) {
    h.raw("<p class=\"note\">");
    if (m.results_doc_href.empty()) {
      h.text(kReproductionDocText);
    } else {
      h.raw(fmt::format("<a href=\"{}\">docs/results.md</a>", url_path(m.results_doc_href)));
      h.text(std::string_view(kReproductionDocText)
                 .substr(std::string_view("docs/results.md").size()));
    }
    h.raw("</p>\n");
  }
  h.raw("</section>\n\n");
}

}  // namespace

std::string render_html_page(const ReportModel& m) {
  Html h;
  h.raw("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n");
  h.raw("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n");
  h.raw(fmt::format("<meta name=\"generator\"{}>\n",
                    attr("content", fmt::format("auvplan {} ({})", m.tool_version, m.git_commit))));
  h.element("title", m.title);
  h.raw("\n<style>");
  h.raw(kCss);
  h.raw("</style>\n</head>\n<body>\n<header class=\"top\">\n");
  h.element("h1", m.title);
  h.raw("\n<p>");
  if (m.paper) {
    h.text(
        "Liu, Zhao, Gao and Liu, “Three-Dimensional Path Planning Method for Autonomous Underwater "
        "Vehicle "
        "Based on Modified Firefly Algorithm”, Mathematical Problems in Engineering, 2015 — "
        "re-run with auvplan: what reproduces and what does not is listed first.");
  } else if (m.suite && m.scenarios.empty()) {
    h.text("A benchmark suite swept with auvplan: every scenario, algorithm and run.");
  } else {
    h.text("Path planning results of auvplan.");
  }
  h.raw("</p>\n<p>");
  h.text(fmt::format("auvplan {}, commit {} · made with ", m.tool_version, m.git_commit));
  h.element("code", m.command);
  h.raw(
      "</p>\n</header>\n<div class=\"layout\">\n<nav class=\"toc\" "
      "aria-label=\"Contents\">\n<h2>Contents</h2>\n<ol>\n");
  auto toc = [&](const std::string& anchor, const std::string& label) {
    h.raw(fmt::format("<li><a href=\"#{}\">", html_escape(anchor)));
    h.text(label);
    h.raw("</a></li>\n");
  };
  const std::vector<ReproductionPoint> reproduction = reproduction_points(m);
  if (!reproduction.empty()) toc("reproduction", reproduction_heading(m));
  toc("summary", "Summary");
  if (m.suite) toc("suite", "Benchmark suite");
  if (m.bench) {
    toc("table2", "Table 2: small ranges");
    toc("table4", "Table 4: wide ranges");
    toc("convergence", "Figures 5–16: convergence");
  }
  if (m.ablation) toc("ablation", "AMFA ablation");
  const PageTable peers = peers_summary_table(m);
  const bool has_peers = !peers.body.empty() || m.pagmo_bench.has_value();
  if (has_peers) toc("peers", "Peers: OMPL and pagmo2");
  for (const auto& s : m.scenarios) toc(fmt::format("sc-{}", s.id), s.title);
  toc("provenance", "Provenance");
  h.raw("</ol>\n</nav>\n<main>\n");

  if (!reproduction.empty()) write_reproduction(h, m, reproduction);

  // --- summary ---------------------------------------------------------------------------------
  h.raw("<section id=\"summary\">\n<h2>Summary</h2>\n");
  if (!m.scenarios.empty()) {
    h.element(
        "p",
        "Each scenario's best path (lowest cost, collision-free runs first); lengths in the "
        "planning frame "
        "(horizontal distances divided by the scenario's compression) and in real kilometres.",
        "class=\"lede\"");
    write_table(h, summary_table(m));
  }
  if (m.bench) {
    h.element("p",
              fmt::format("Benchmark functions: {} algorithms × {} functions × {} runs × {} "
                          "evaluations (D = {}); "
                          "our values beside the paper's in Tables 2 and 4 below.",
                          m.bench->summary.algorithms.size(), bench_functions(*m.bench).size(),
                          m.bench->summary.runs, thousands(m.bench->summary.evaluations),
                          m.bench->summary.dimension),
              "class=\"lede\"");
  }
  h.raw("</section>\n\n");
  if (m.suite) write_suite(h, *m.suite);

  // --- the paper's benchmark experiment ---------------------------------------------------------
  if (m.bench) {
    const auto& b = *m.bench;
    for (const std::string range : {"small", "wide"}) {
      const bool small = range == "small";
      h.raw(fmt::format("<section id=\"{}\">\n<h2>Table {}: benchmark functions, {} ranges</h2>\n",
                        small ? "table2" : "table4", small ? 2 : 4, range));
      if (small) {
        h.raw("<details><summary>Settings and algorithm parameters</summary>\n");
        write_facts(h, bench_settings_facts(b));
        write_table(h, bench_parameters_table(b));
        h.raw("</details>\n");
      }
      write_table(h, paper_table(b, range));
      h.raw("</section>\n\n");
    }
    h.raw(
        "<section id=\"convergence\">\n<h2>Figures 5–16: convergence on the benchmark "
        "functions</h2>\n");
    h.element("p",
              "Best value found against objective evaluations (log scale) for each algorithm: the "
              "median over the "
              "runs, with the interquartile range shaded. Click a figure for the full-size image.",
              "class=\"lede\"");
    write_figures(h, b.figures, false);
    h.element("h3", "Data files");
    write_file_list(h, b.files);
    h.raw("</section>\n\n");
  }
  if (m.ablation) {
    const auto& a = *m.ablation;
    h.raw("<section id=\"ablation\">\n<h2>AMFA ablation</h2>\n");
    h.element("p",
              "What each ingredient of AMFA is worth: every variant changes one option of the "
              "default AMFA.",
              "class=\"lede\"");
    for (const std::string range : {"small", "wide"}) write_table(h, ablation_table(a, range));
    h.element("h3", "Data files");
    write_file_list(h, a.files);
    h.raw("</section>\n\n");
  }

  if (has_peers) {
    h.raw("<section id=\"peers\">\n<h2>Peers: OMPL planners and pagmo2 optimizers</h2>\n");
    if (!peers.body.empty()) {
      h.element("p", kPeersLede, "class=\"lede\"");
      write_table(h, peers);
      h.element("p", kPeersCaveat, "class=\"note\"");
    }
    if (m.pagmo_bench) {
      h.element("p", kPagmoLede, "class=\"lede\"");
      for (const std::string range : {"small", "wide"})
        write_table(h, pagmo_table(*m.pagmo_bench, range));
      h.element("h3", "Data files");
      write_file_list(h, m.pagmo_bench->files);
    }
    h.raw("</section>\n\n");
  }

  for (const auto& s : m.scenarios) write_scenario(h, s);

  // --- provenance ------------------------------------------------------------------------------
  h.raw("<section id=\"provenance\">\n<h2>Provenance</h2>\n");
  PageFacts prov = {{"Tool", fmt::format("auvplan {}", m.tool_version)},
                    {"Git commit", m.git_commit},
                    {"Command", m.command}};
  for (const auto& s : m.scenarios) {
    prov.emplace_back(s.title,
                      fmt::format("{} (SHA-256 {}), seed {}, {}", s.record.provenance.scenario_file,
                                  s.record.provenance.scenario_sha256, s.record.request.seed,
                                  s.reused ? "reused" : "computed"));
  }
  if (m.bench)
    prov.emplace_back("Benchmark", fmt::format("seed {}, {}", m.bench->summary.seed,
                                               m.bench->reused ? "reused" : "computed"));
  if (m.ablation)
    prov.emplace_back("Ablation", fmt::format("seed {}, {}", m.ablation->summary.seed,
                                              m.ablation->reused ? "reused" : "computed"));
  write_facts(h, prov);
  h.element("p",
            "Every PNG carries the same provenance in tEXt chunks (tool version, commit, scenario "
            "hash, seed); "
            "every result folder holds report-inputs.json, whose key decides whether a later "
            "report may reuse it.",
            "class=\"note\"");
  h.raw("</section>\n");
  h.raw("<footer>");
  h.text(fmt::format("Generated by auvplan {} ({}). Static page: no scripts, no external assets.",
                     m.tool_version, m.git_commit));
  h.raw("</footer>\n</main>\n</div>\n</body>\n</html>\n");
  return std::move(h.str());
}

}  // namespace auvplan::report
