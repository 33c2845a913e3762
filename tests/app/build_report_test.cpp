// SPDX-License-Identifier: MIT
// End-to-end tests of build_report on the tiny scenario: every section is there, every link and
// image resolves, the page is well-formed HTML, results are reused when (and only when) the
// inputs are unchanged, and bad input writes nothing.
#include "app/build_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <regex>
#include <set>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/sha256.h"
#include "render/image.h"
#include "results/result_inputs.h"

namespace auvplan::app {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = AUVPLAN_SOURCE_DIR;

fs::path fresh_dir(const std::string& tag) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvplan-report-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

ReportOptions tiny_options(const fs::path& out, const fs::path& scenario) {
  ReportOptions o;
  o.scenarios = {scenario};
  o.output_dir = out;
  o.threads = 2;
  o.progress = {.style = ProgressStyle::kSilent, .out = nullptr};
  o.command = "auvplan report scenarios/tiny-ridge.yaml";
  return o;
}

// A strict HTML checker on top of Python's tokenizer (html.parser accepts anything; the rules
// here reject what browsers would silently repair): balanced and properly nested tags, no
// self-closing non-void elements, known entities only, unique ids, table cells only inside rows,
// no block element inside <p>, no nested links, a doctype, and nothing loaded from outside the
// folder: every href/src is a local file that exists, or '#id' with that id on the page.
constexpr const char* kHtmlChecker = R"py(
import html.entities, html.parser, os, sys, urllib.parse
VOID = {'area','base','br','col','embed','hr','img','input','link','meta','source','track','wbr'}
BLOCK = {'div','table','ul','ol','dl','section','nav','main','header','footer','figure','pre','details',
         'h1','h2','h3','h4','h5','h6','p','blockquote','form'}
PARENTS = {'tr': {'thead','tbody','tfoot','table'}, 'td': {'tr'}, 'th': {'tr'}, 'li': {'ul','ol'},
           'dt': {'dl'}, 'dd': {'dl'}, 'thead': {'table'}, 'tbody': {'table'}, 'figcaption': {'figure'},
           'summary': {'details'}}
class Checker(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=False)
        self.stack, self.errors, self.ids, self.links, self.doctype = [], [], set(), [], False
    def err(self, msg):
        self.errors.append('%d:%d: %s' % (self.getpos()[0], self.getpos()[1] + 1, msg))
    def handle_decl(self, decl):
        if decl.lower() == 'doctype html': self.doctype = True
        else: self.err('unexpected declaration ' + decl)
    def handle_starttag(self, tag, attrs):
        names = [a for a, _ in attrs]
        if len(names) != len(set(names)): self.err('duplicate attribute in <%s>' % tag)
        for a, v in attrs:
            if v is None and a not in ('open', 'hidden'): self.err('attribute %s of <%s> has no value' % (a, tag))
            if a == 'id':
                if v in self.ids: self.err('duplicate id ' + v)
                self.ids.add(v)
            if a in ('href', 'src'): self.links.append((self.getpos()[0], v))
        if tag in ('script', 'iframe', 'object'): self.err('<%s> not allowed in a static report' % tag)
        if tag == 'link': self.err('<link> would load an external asset')
        if tag in PARENTS and (not self.stack or self.stack[-1] not in PARENTS[tag]):
            self.err('<%s> inside <%s>' % (tag, self.stack[-1] if self.stack else 'nothing'))
        if 'p' in self.stack and tag in BLOCK: self.err('block <%s> inside <p>' % tag)
        if tag == 'a' and 'a' in self.stack: self.err('nested <a>')
        if tag not in VOID: self.stack.append(tag)
    def handle_startendtag(self, tag, attrs):
        if tag not in VOID: self.err('self-closing non-void <%s/>' % tag)
        self.handle_starttag(tag, attrs)
    def handle_endtag(self, tag):
        if tag in VOID: self.err('end tag for void </%s>' % tag); return
        if not self.stack or self.stack[-1] != tag:
            self.err('</%s> closes <%s>' % (tag, self.stack[-1] if self.stack else 'nothing')); return
        self.stack.pop()
    def handle_entityref(self, name):
        if name not in html.entities.name2codepoint: self.err('unknown entity &%s;' % name)
    def handle_data(self, data):
        if '<' in data or ('&' in data and self.stack and self.stack[-1] not in ('style',)):
            self.err('unescaped markup character in text: %r' % data[:40])
page = sys.argv[1]
c = Checker()
c.feed(open(page, encoding='utf-8').read())
c.close()
if not c.doctype: c.errors.append('no <!DOCTYPE html>')
if c.stack: c.errors.append('unclosed: ' + ' '.join(c.stack))
base = os.path.dirname(os.path.abspath(page))
for line, v in c.links:
    u = urllib.parse.urlsplit(v)
    if u.scheme or u.netloc or v.startswith('/'): c.errors.append('%d: external or absolute link %s' % (line, v))
    elif v.startswith('#'):
        if v[1:] not in c.ids: c.errors.append('%d: no id for %s' % (line, v))
    elif not os.path.isfile(os.path.join(base, urllib.parse.unquote(u.path))):
        c.errors.append('%d: missing file %s' % (line, v))
for e in c.errors: print(e)
print('links checked: %d' % len(c.links))
sys.exit(1 if c.errors else 0)
)py";

// Runs the checker on `page`; returns its output, sets `ok`.
std::string check_html(const fs::path& page, bool& ok) {
  const fs::path script = page.parent_path() / "check_html.py";
  const fs::path log = page.parent_path() / "check_html.log";
  write_file_atomically(script, std::string(kHtmlChecker));
  const std::string cmd =
      "python3 '" + script.string() + "' '" + page.string() + "' > '" + log.string() + "' 2>&1";
  ok = std::system(cmd.c_str()) == 0;
  std::string out = read_file(log);
  fs::remove(script);
  fs::remove(log);
  return out;
}

// Relative links and image sources of a page (our own, simpler extraction: independent of the
// Python checker).
std::set<std::string> local_targets(const std::string& html) {
  std::set<std::string> out;
  const std::regex attr(R"re((?:href|src)="([^"#][^"]*)")re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), attr); it != std::sregex_iterator();
       ++it) {
    out.insert((*it)[1].str());
  }
  return out;
}

class TinyReport : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = new fs::path(fresh_dir("tiny"));
    outcome_ =
        new ReportOutcome(build_report(tiny_options(*out_, kSource / "scenarios/tiny-ridge.yaml")));
    html_ = new std::string(read_file(*out_ / "index.html"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*out_);
    delete out_;
    delete outcome_;
    delete html_;
  }
  static fs::path* out_;
  static ReportOutcome* outcome_;
  static std::string* html_;
};
fs::path* TinyReport::out_ = nullptr;
ReportOutcome* TinyReport::outcome_ = nullptr;
std::string* TinyReport::html_ = nullptr;

TEST_F(TinyReport, PageHasEverySectionOfAScenario) {
  const std::string& h = *html_;
  for (const char* needle : {"<!DOCTYPE html>",
                             "id=\"summary\"",
                             "id=\"sc-tiny-ridge\"",
                             "id=\"provenance\"",
                             "<h3>Result</h3>",
                             "<h3>Settings</h3>",
                             "Per-algorithm statistics over 1 run",
                             "<h3>Figures</h3>",
                             "Cost E = ω1·E_L + ω2·E_D",
                             "Length term E_L",
                             "Danger term E_D",
                             "Length, planning frame",
                             "Length, real",
                             "Minimum clearance",
                             "Scenario SHA-256",
                             "Base seed",
                             "Tool version",
                             "Git commit",
                             "Inputs key",
                             "beta0 = 1",
                             "Terrain and path in 3D",
                             "Plan view",
                             "Depth profile",
                             "Convergence",
                             "tiny-ridge/result.json"}) {
    EXPECT_NE(h.find(needle), std::string::npos) << "missing: " << needle;
  }
  EXPECT_NE(h.find(sha256_file(kSource / "scenarios/tiny-ridge.yaml")), std::string::npos);
  // Not the paper report: no benchmark sections; no OMPL planner: no peers section.
  EXPECT_EQ(h.find("id=\"table2\""), std::string::npos);
  EXPECT_EQ(h.find("id=\"peers\""), std::string::npos);
  EXPECT_NE(h.find("Shared metrics"), std::string::npos);
  EXPECT_EQ(h.find("<script"), std::string::npos);
}

TEST_F(TinyReport, EveryReferencedFileExists) {
  const auto targets = local_targets(*html_);
  EXPECT_GE(targets.size(), 10u);
  for (const auto& t : targets) {
    EXPECT_TRUE(fs::is_regular_file(*out_ / t)) << t;
  }
  for (const auto& stem : {"terrain3d", "plan_view", "depth_profile", "convergence"}) {
    EXPECT_TRUE(targets.count(std::string("tiny-ridge/") + stem + ".png")) << stem;
  }
  // The Markdown summary links the same figures.
  const std::string md = read_file(*out_ / "report.md");
  EXPECT_NE(md.find("(tiny-ridge/terrain3d.png)"), std::string::npos);
  EXPECT_NE(md.find("## tiny-ridge"), std::string::npos);
  // Everything the outcome lists was written.
  for (const auto& f : outcome_->written) EXPECT_TRUE(fs::is_regular_file(*out_ / f)) << f;
}

TEST_F(TinyReport, PageIsValidHtml) {
  bool ok = false;
  const std::string log = check_html(*out_ / "index.html", ok);
  EXPECT_TRUE(ok) << log;
  EXPECT_NE(log.find("links checked"), std::string::npos) << log;
}

TEST_F(TinyReport, CheckerRejectsBrokenPages) {
  // The checker must be able to fail: a page with a mis-nested tag and a dangling link.
  const fs::path bad = *out_ / "bad.html";
  write_file_atomically(
      bad, std::string("<!DOCTYPE html><html><body><p><div>x</div></p><a href=\"nope.png\">n</a>"
                       "<b><i>y</b></i></body></html>"));
  bool ok = true;
  const std::string log = check_html(bad, ok);
  EXPECT_FALSE(ok);
  EXPECT_NE(log.find("block <div> inside <p>"), std::string::npos) << log;
  EXPECT_NE(log.find("missing file nope.png"), std::string::npos) << log;
  EXPECT_NE(log.find("</b> closes <i>"), std::string::npos) << log;
  fs::remove(bad);
}

TEST_F(TinyReport, FiguresCarryProvenanceInTextChunks) {
  const std::string png = read_file(*out_ / "tiny-ridge/terrain3d.png");
  const auto text = render::read_png_text(
      std::span(reinterpret_cast<const std::uint8_t*>(png.data()), png.size()));
  auto value = [&](const std::string& key) {
    for (const auto& [k, v] : text) {
      if (k == key) return v;
    }
    return std::string("<absent>");
  };
  EXPECT_EQ(value("auvplan:scenario_sha256"), sha256_file(kSource / "scenarios/tiny-ridge.yaml"));
  EXPECT_EQ(value("auvplan:seed"), "1");
  EXPECT_EQ(value("auvplan:algorithms"), "amfa");
  EXPECT_NE(value("Software").find("auvplan"), std::string::npos);
}

TEST_F(TinyReport, OutcomeListsTheStep) {
  ASSERT_EQ(outcome_->steps.size(), 1u);
  EXPECT_EQ(outcome_->steps[0].kind, "plan");
  EXPECT_FALSE(outcome_->steps[0].reused);
  EXPECT_EQ(outcome_->steps[0].figures_written, 5);  // the four plan figures and length_time
  EXPECT_TRUE(fs::is_regular_file(*out_ / "tiny-ridge" / results::kInputsFileName));
}

TEST(ReportReuse, SecondRunReusesAndAChangedScenarioReplans) {
  const fs::path out = fresh_dir("reuse");
  const fs::path work = fresh_dir("reuse-src");
  fs::create_directories(work);
  const fs::path scenario = work / "tiny-ridge.yaml";
  fs::copy_file(kSource / "scenarios/tiny-ridge.yaml", scenario);

  const auto first = build_report(tiny_options(out, scenario));
  ASSERT_EQ(first.steps.size(), 1u);
  EXPECT_FALSE(first.steps[0].reused);
  const auto result_time = fs::last_write_time(out / "tiny-ridge/result.json");
  const std::string page1 = read_file(out / "index.html");

  const auto second = build_report(tiny_options(out, scenario));
  EXPECT_TRUE(second.steps[0].reused);
  EXPECT_EQ(second.steps[0].figures_written, 0);
  EXPECT_EQ(fs::last_write_time(out / "tiny-ridge/result.json"), result_time);  // not re-planned
  EXPECT_EQ(std::count(second.written.begin(), second.written.end(), "tiny-ridge/result.json"), 0);
  // The page differs only in saying the results were reused.
  std::string page2 = read_file(out / "index.html");
  EXPECT_NE(page2.find("reused from an earlier run"), std::string::npos);

  // A missing figure alone is re-rendered from the saved results, without re-planning.
  fs::remove(out / "tiny-ridge/plan_view.png");
  const auto third = build_report(tiny_options(out, scenario));
  EXPECT_TRUE(third.steps[0].reused);
  EXPECT_EQ(third.steps[0].figures_written, 1);
  EXPECT_TRUE(fs::is_regular_file(out / "tiny-ridge/plan_view.png"));
  EXPECT_EQ(fs::last_write_time(out / "tiny-ridge/result.json"), result_time);

  // Changing the scenario file re-plans.
  std::string yaml = read_file(scenario);
  yaml.replace(yaml.find("seed: 1"), 7, "seed: 2");
  write_file_atomically(scenario, yaml);
  const auto fourth = build_report(tiny_options(out, scenario));
  EXPECT_FALSE(fourth.steps[0].reused);
  EXPECT_EQ(fourth.steps[0].reason, "inputs changed (scenario file)");
  EXPECT_EQ(fourth.model.scenarios[0].record.request.seed, 2u);

  // --runs is a setting: changing it re-plans too; --force always does.
  auto more_runs = tiny_options(out, scenario);
  more_runs.runs = 2;
  const auto fifth = build_report(more_runs);
  EXPECT_FALSE(fifth.steps[0].reused);
  EXPECT_EQ(fifth.steps[0].reason, "inputs changed (settings)");
  EXPECT_EQ(fifth.model.scenarios[0].record.result.runs.size(), 2u);
  more_runs.force = true;
  EXPECT_FALSE(build_report(more_runs).steps[0].reused);
  EXPECT_EQ(page1.find("reused from an earlier run"), std::string::npos);
  fs::remove_all(out);
  fs::remove_all(work);
}

TEST(ReportInput, BadInputWritesNothing) {
  const fs::path out = fresh_dir("bad");
  const fs::path work = fresh_dir("bad-src");
  fs::create_directories(work);
  write_file_atomically(work / "broken.yaml", std::string("name: broken\nregion: 3\n"));
  // The good scenario comes first: nothing may be written before every input is validated.
  auto o = tiny_options(out, kSource / "scenarios/tiny-ridge.yaml");
  o.scenarios.push_back(work / "broken.yaml");
  EXPECT_THROW(build_report(o), InputError);
  EXPECT_FALSE(fs::exists(out));

  // Two scenarios with the same name would share a folder.
  o.scenarios = {kSource / "scenarios/tiny-ridge.yaml", kSource / "scenarios/tiny-ridge.yaml"};
  try {
    build_report(o);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("already used by"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));

  o.scenarios.clear();
  EXPECT_THROW(build_report(o), UsageError);
  fs::remove_all(work);
}

// A scenario with OMPL peers: the page gains the peers section and every scenario section the
// shared metrics; the ratio shown is AMFA's median length over the best OMPL planner's, recomputed
// here from the result files' runs.
TEST(ReportPeers, PeersSectionComparesAmfaWithTheBestOmplPlanner) {
  const fs::path out = fresh_dir("peers");
  const fs::path work = fresh_dir("peers-src");
  fs::create_directories(work);
  std::string yaml = read_file(kSource / "scenarios/tiny-ridge.yaml");
  const std::string from = "algorithms: [amfa]";
  ASSERT_NE(yaml.find(from), std::string::npos);
  yaml.replace(yaml.find(from), from.size(),
               "algorithms: [amfa, ompl-rrtconnect, ompl-rrtstar]\n  runs: 3\n"
               "  ompl: {match_time_of: amfa, simplify: true}");
  write_file_atomically(work / "tiny-peers.yaml", yaml);
  const ReportOutcome outcome = build_report(tiny_options(out, work / "tiny-peers.yaml"));
  const std::string html = read_file(out / "index.html");
  for (const char* needle : {"id=\"peers\"", "Peers: OMPL planners and pagmo2 optimizers",
                             "Shared metrics", "OMPL RRT-Connect", "OMPL RRT*",
                             "Median evaluations / states checked", "wall-time budget"}) {
    EXPECT_NE(html.find(needle), std::string::npos) << "missing: " << needle;
  }
  EXPECT_TRUE(fs::is_regular_file(out / "tiny-ridge" / "metrics.csv"));

  ASSERT_EQ(outcome.model.scenarios.size(), 1u);
  const auto& runs = outcome.model.scenarios[0].record.result.runs;
  ASSERT_EQ(runs.size(), 9u);
  auto median_km = [&](const std::string& id) {
    std::vector<double> km;
    for (const auto& r : runs)
      if (r.algorithm == id) km.push_back(r.length_km);
    std::sort(km.begin(), km.end());
    return km.size() % 2 == 1 ? km[km.size() / 2]
                              : 0.5 * (km[km.size() / 2 - 1] + km[km.size() / 2]);
  };
  auto mostly_feasible = [&](const std::string& id) {
    int n = 0, ok = 0;
    for (const auto& r : runs) {
      if (r.algorithm != id) continue;
      ++n;
      ok += r.status == planning::PlanStatus::kFeasible;
    }
    return 2 * ok > n;
  };
  double best_peer = std::numeric_limits<double>::infinity();
  for (const char* id : {"ompl-rrtconnect", "ompl-rrtstar"}) {
    if (mostly_feasible(id)) best_peer = std::min(best_peer, median_km(id));
  }
  ASSERT_TRUE(std::isfinite(best_peer)) << "no OMPL planner was mostly feasible";
  const std::string ratio = fmt::format("{:.3f}", median_km("amfa") / best_peer);
  const auto peers_at = html.find("id=\"peers\"");
  const auto peers_end = html.find("</section>", peers_at);
  EXPECT_NE(html.substr(peers_at, peers_end - peers_at).find(">" + ratio + "<"), std::string::npos)
      << "ratio " << ratio;

  bool ok = false;
  const std::string log = check_html(out / "index.html", ok);
  EXPECT_TRUE(ok) << log;
  fs::remove_all(out);
  fs::remove_all(work);
}

// The paper report with one run of everything: every section the issue lists is on the page,
// every referenced file exists, and the page is valid HTML.
TEST(ReportPaper, OneRunOfEverythingHasEverySection) {
  const fs::path out = fresh_dir("paper");
  ReportOptions o;
  o.paper = true;
  o.paper_scenario_dir = kSource / "scenarios";
  o.paper_settings.bench_runs = 1;
  o.paper_settings.ablation_runs = 1;
  o.paper_settings.plan_runs = 1;
  o.paper_settings.pagmo_runs = 1;
  o.output_dir = out;
  o.threads = 2;
  o.progress = {.style = ProgressStyle::kSilent, .out = nullptr};
  o.command = "auvplan report --paper";
  const ReportOutcome outcome = build_report(o);
  const std::string html = read_file(out / "index.html");
  for (const char* needle :
       {"id=\"table2\"", "id=\"table4\"", "id=\"convergence\"", "id=\"ablation\"", "id=\"peers\"",
        "id=\"pagmo-small\"", "id=\"pagmo-wide\"", "id=\"sc-paper-exp1\"", "id=\"sc-paper-exp2\"",
        "pagmo2 CMA-ES (different implementation)", "pagmo2 2.18", "OMPL Informed RRT*",
        "OMPL BIT*", "AMFA / best OMPL length", "Path length against wall time"}) {
    EXPECT_NE(html.find(needle), std::string::npos) << "missing: " << needle;
  }
  // What reproduces comes first, from the model, and links docs/results.md of these sources.
  const auto reproduction = html.find("<h2>What reproduces and what does not</h2>");
  ASSERT_NE(reproduction, std::string::npos);
  EXPECT_LT(reproduction, html.find("<h2>Summary</h2>"));
  for (const char* needle : {"<strong>Exact zeros</strong>: AMFA ended exactly at 0 in",
                             "<strong>AMFA against PSO</strong>: AMFA&#39;s mean final value",
                             "<strong>Path length against OMPL</strong>: Experiment 1"}) {
    EXPECT_NE(html.find(needle), std::string::npos) << "missing: " << needle;
  }
  ASSERT_FALSE(outcome.model.results_doc_href.empty());
  EXPECT_TRUE(fs::is_regular_file(out / outcome.model.results_doc_href))
      << outcome.model.results_doc_href;
  EXPECT_EQ(outcome.model.title.find("reproduced"), std::string::npos);
  // Alt texts name the figure and its experiment.
  EXPECT_NE(html.find("alt=\"Plan view of Experiment 2 (paper Figure 18)\""), std::string::npos);
  EXPECT_NE(html.find("alt=\"Terrain and path in 3D of Experiment 1 (paper Figure 17)\""),
            std::string::npos);
  ASSERT_TRUE(outcome.model.bench && outcome.model.ablation && outcome.model.pagmo_bench);
  EXPECT_EQ(outcome.model.bench->figures.size(), 12u);
  // Our PSO and GA, then pagmo2's four.
  ASSERT_EQ(outcome.model.pagmo_bench->summary.algorithms.size(), 6u);
  EXPECT_EQ(outcome.model.pagmo_bench->summary.algorithms[2].id, "pagmo-pso");
  for (const auto& s : outcome.model.scenarios) {
    EXPECT_EQ(s.record.result.runs.size(), 8u) << s.id;  // four optimizers, four OMPL planners
    for (const auto& f : s.figures) EXPECT_TRUE(f.exists) << f.file;
  }
  bool ok = false;
  const std::string log = check_html(out / "index.html", ok);
  EXPECT_TRUE(ok) << log;
  fs::remove_all(out);
}

TEST(ScenarioFolderName, KeepsSafeCharactersOnly) {
  EXPECT_EQ(results::scenario_folder_name("paper-exp1"), "paper-exp1");
  EXPECT_EQ(results::scenario_folder_name("my reef/2"), "my-reef-2");
  EXPECT_EQ(results::scenario_folder_name(".."), "scenario");
}

// `report --paper` away from the repository root: the paper's scenarios are not there, and the
// message says where they are looked for; nothing is written.
TEST(ReportPaper, SaysWhereThePaperScenariosAreLookedFor) {
  const fs::path out = fresh_dir("paper-elsewhere");
  ReportOptions o = tiny_options(out, kSource / "scenarios/tiny-ridge.yaml");
  o.scenarios.clear();
  o.paper = true;
  o.paper_scenario_dir = fresh_dir("no-scenarios");
  try {
    build_report(o);
    FAIL() << "a paper report ran without the paper's scenarios";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(
        what.find((o.paper_scenario_dir / "paper-exp1.yaml").string() + ": error: cannot read"),
        std::string::npos)
        << what;
    EXPECT_NE(what.find("run it from the repository root"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace auvplan::app
