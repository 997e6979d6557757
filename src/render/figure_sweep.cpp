// sweep.png (the outputs against the swept keys) and the file-level drawSweepFigures.
#include "render/figure_sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <set>

#include "render/figure_parts.hpp"
#include "render/figures.hpp"

namespace subgrade::render {

using namespace detail;
namespace fs = std::filesystem;

namespace {

constexpr int kMaxPanels = 6;

const char* outputTitle(SweepOutput o) {
  switch (o) {
    case SweepOutput::SettlementFMax:
      return "plate settlement at F_{max} [mm]";
    case SweepOutput::SettlementEnd:
      return "plate settlement at the end [mm]";
    case SweepOutput::Ev2:
      return "E_{v2} [MN/m^{2}]";
  }
  return "";
}

double outputScale(SweepOutput o) { return o == SweepOutput::Ev2 ? 1e-6 : 1e3; }

bool asNumber(const std::string& s, double& v) {
  if (s.empty()) return false;
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  const auto res = std::from_chars(first, s.data() + s.size(), v);
  return res.ec == std::errc() && res.ptr == s.data() + s.size() && std::isfinite(v);
}

// How the values of one key map onto a panel's x axis: numbers (linear or log10) or categories in
// the order they first appear.
struct KeyAxis {
  std::string key;
  bool numeric = true;
  bool log = false;
  std::vector<std::string> categories;
  double lo = 0.0, hi = 1.0;  // axis range in axis units (log10 for log axes)
  double at(const std::string& v) const {
    if (!numeric) {
      const auto it = std::find(categories.begin(), categories.end(), v);
      return static_cast<double>(it - categories.begin());
    }
    double x = 0.0;
    asNumber(v, x);
    return log ? std::log10(x) : x;
  }
};

KeyAxis keyAxis(const SweepTable& t, int key, bool force_categories) {
  KeyAxis a;
  a.key = t.keys[static_cast<std::size_t>(key)];
  std::vector<double> nums;
  for (const auto& r : t.runs) {
    if (r.status != "ok") continue;
    const auto& v = r.values[static_cast<std::size_t>(key)];
    if (std::find(a.categories.begin(), a.categories.end(), v) == a.categories.end())
      a.categories.push_back(v);
    double x = 0.0;
    if (asNumber(v, x)) {
      nums.push_back(x);
    } else {
      a.numeric = false;
    }
  }
  if (force_categories || nums.empty()) a.numeric = false;
  if (!a.numeric) {
    a.lo = -0.5;
    a.hi = static_cast<double>(a.categories.size()) - 0.5;
    return a;
  }
  const auto [mn, mx] = std::minmax_element(nums.begin(), nums.end());
  // Stiffnesses and viscosities are swept over decades: a log axis once they span 20x.
  a.log = *mn > 0.0 && *mx >= 20.0 * *mn;
  double lo = a.log ? std::log10(*mn) : *mn, hi = a.log ? std::log10(*mx) : *mx;
  const double pad = hi > lo ? 0.08 * (hi - lo) : (lo != 0.0 ? 0.1 * std::abs(lo) : 1.0);
  a.lo = lo - pad;
  a.hi = hi + pad;
  return a;
}

std::string axisLabel(const SweepTable& t, const std::string& key) {
  const auto it = t.units.find(key);
  return it == t.units.end() || it->second.empty() ? key : key + " [" + it->second + "]";
}

void dot(Canvas& cv, Point c, double r, Rgb col) {
  std::vector<Point> pts;
  for (int k = 0; k < 20; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 20.0;
    pts.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  cv.fillConvex(pts, col);
}

struct PanelSpec {
  SweepOutput output;
  int key = -1;  // x key index into table.keys, -1: the row number
  bool seed_mode = false;
};

void drawOutputPanel(Canvas& cv, const PixelRect& cell, const SweepTable& t,
                     const std::vector<std::vector<std::size_t>>& groups, const PanelSpec& p,
                     const PlotStyle& st, std::vector<Axes>& axes_out) {
  const PixelRect frame{cell.left + 150, cell.top + 70, cell.right - 40, cell.bottom - 120};
  const auto o = static_cast<std::size_t>(p.output);
  const double scale = outputScale(p.output);
  KeyAxis xa;
  if (p.key >= 0) {
    xa = keyAxis(t, p.key, p.seed_mode);
  } else {
    xa.key = "row";
    xa.numeric = false;
    for (const auto& r : t.runs)
      if (r.status == "ok") xa.categories.push_back(std::to_string(r.row));
    xa.lo = -0.5;
    xa.hi = static_cast<double>(xa.categories.size()) - 0.5;
  }
  const auto xOf = [&](const SweepRun& r) {
    return p.key >= 0 ? xa.at(r.values[static_cast<std::size_t>(p.key)])
                      : xa.at(std::to_string(r.row));
  };
  // Per scenario and group: the statistics drawn as bars (or as lines in seed mode).
  std::vector<std::vector<SpreadStats>> stats(kSweepScenarios.size());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t s = 0; s < kSweepScenarios.size(); ++s) {
    for (const auto& g : groups) {
      std::vector<double> v;
      for (std::size_t r : g) v.push_back(t.runs[r].outputs[s][o] * scale);
      const SpreadStats q = spreadStats(v);
      stats[s].push_back(q);
      if (q.n == 0) continue;
      lo = std::min({lo, q.min, q.mean - q.sd});
      hi = std::max({hi, q.max, q.mean + q.sd});
    }
  }
  if (!(hi >= lo)) {
    lo = 0.0;
    hi = 1.0;
  }
  const double pad = hi > lo ? 0.1 * (hi - lo) : std::max(0.05 * std::abs(hi), 1e-3);
  const Axes ax{frame, xa.lo, xa.hi, lo - pad, hi + pad};
  axes_out.push_back(ax);
  std::vector<double> xt;
  if (!xa.numeric) {
    for (std::size_t k = 0; k < xa.categories.size(); ++k) xt.push_back(static_cast<double>(k));
  } else if (xa.log) {
    for (double d = std::ceil(xa.lo); d <= xa.hi; d += 1.0) xt.push_back(d);
  } else {
    xt = niceTicks(xa.lo, xa.hi, 6);
  }
  const auto yt = niceTicks(ax.y0, ax.y1, 6);
  drawGrid(cv, ax, xt, yt, st);
  cv.clip(frame);
  // Scenarios side by side around each x, so their markers do not hide each other.
  const double shift[2] = {-7.0, 7.0};
  for (std::size_t s = 0; s < kSweepScenarios.size(); ++s) {
    const Rgb c = loadSettlementColor(kSweepScenarios[s]);
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
      const SpreadStats& q = stats[s][gi];
      if (q.n == 0) continue;
      if (p.seed_mode) {
        const double ym = ax.py(q.mean);
        cv.polyline({{frame.left, ym}, {frame.right, ym}}, 3.0, c);
        if (q.n > 1) {
          for (double y : {q.mean - q.sd, q.mean + q.sd})
            cv.polyline({{frame.left, ax.py(y)}, {frame.right, ax.py(y)}}, 1.6, c, {12.0, 8.0});
        }
        continue;
      }
      if (q.n < 2) continue;
      const double x = ax.px(xOf(t.runs[groups[gi].front()])) + 3.0 * shift[s];
      cv.polyline({{x, ax.py(q.mean - q.sd)}, {x, ax.py(q.mean + q.sd)}}, 2.4, c);
      for (double y : {q.mean - q.sd, q.mean + q.sd})
        cv.polyline({{x - 8, ax.py(y)}, {x + 8, ax.py(y)}}, 2.4, c);
      cv.fillRect({x - 7, ax.py(q.mean) - 7, x + 7, ax.py(q.mean) + 7}, c);
    }
    for (const auto& r : t.runs) {
      const double v = r.outputs[s][o] * scale;
      if (r.status != "ok" || !std::isfinite(v)) continue;
      dot(cv, {ax.px(xOf(r)) + shift[s], ax.py(v)}, 7.5, c);
    }
  }
  cv.unclip();
  drawAxes(cv, ax, xt, yt, xa.numeric && !xa.log, axisLabel(t, xa.key), "", st);
  if (!xa.numeric || xa.log) {
    // Category names or powers of ten under the ticks.
    for (std::size_t k = 0; k < xt.size(); ++k) {
      const std::string label = xa.numeric ? "10^{" + fmt("%.0f", xt[k]) + "}" : xa.categories[k];
      cv.text(label, ax.px(xt[k]), frame.bottom + st.tick_length + 6, st.tick_font, st.ink,
              HAlign::Center, VAlign::Top);
    }
    cv.text(axisLabel(t, xa.key), (frame.left + frame.right) / 2.0,
            frame.bottom + st.tick_length + 16 + st.tick_font * 1.25, st.label_font, st.ink,
            HAlign::Center, VAlign::Top);
  }
  cv.text(outputTitle(p.output), frame.left, cell.top + 45, st.label_font, kInk);
}

bool anyFinite(const SweepTable& t, SweepOutput out) {
  for (const auto& r : t.runs)
    for (std::size_t s = 0; s < kSweepScenarios.size(); ++s)
      if (r.status == "ok" && std::isfinite(r.outputs[s][static_cast<std::size_t>(out)]))
        return true;
  return false;
}

}  // namespace

PanelFigure renderSweepOutputs(const SweepTable& t) {
  const auto groups = sweepEnsembles(t);
  SUBGRADE_ASSERT(!groups.empty(), "sweep.png needs at least one ok run");
  std::vector<SweepOutput> outs;
  for (SweepOutput o : kSweepOutputs)
    if (o != SweepOutput::Ev2 || anyFinite(t, o)) outs.push_back(o);
  // The keys that vary among the ok runs, the seed apart.
  std::vector<int> xkeys;
  for (std::size_t k = 0; k < t.keys.size(); ++k) {
    if (t.keys[k] == kSeedKey) continue;
    std::set<std::string> seen;
    for (const auto& r : t.runs)
      if (r.status == "ok") seen.insert(r.values[k]);
    if (seen.size() > 1) xkeys.push_back(static_cast<int>(k));
  }
  const bool seed_mode = xkeys.empty();
  if (seed_mode) xkeys.push_back(t.keyIndex(kSeedKey));  // -1: against the row number
  const std::size_t cols =
      std::min(xkeys.size(),
               static_cast<std::size_t>(std::max(1, kMaxPanels / static_cast<int>(outs.size()))));
  const std::size_t rows = outs.size();
  PlotStyle st;
  const int cell_w = std::max(900, static_cast<int>(1500 / cols));
  const int W = static_cast<int>(cols) * cell_w, header = 150, cell_h = 640;
  const int H = header + static_cast<int>(rows) * cell_h;
  Canvas cv(W, H, kSupersample);
  PanelFigure out;
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::size_t j = 0; j < cols; ++j) {
      const double x = static_cast<double>(j * static_cast<std::size_t>(cell_w));
      const double y = header + static_cast<double>(i * static_cast<std::size_t>(cell_h));
      drawOutputPanel(cv, {x, y, x + cell_w, y + cell_h}, t, groups, {outs[i], xkeys[j], seed_mode},
                      st, out.axes);
    }
  }
  std::size_t ok = 0;
  for (const auto& r : t.runs) ok += r.status == "ok" ? 1 : 0;
  std::string title =
      "Sweep: " + std::to_string(ok) + " of " + std::to_string(t.runs.size()) + " runs ok";
  if (xkeys.size() > cols)
    title += " (first " + std::to_string(cols) + " of " + std::to_string(xkeys.size()) + " keys)";
  cv.text(title, 150, 50, st.title_font, kInk);
  double lx = 150;
  for (const char* sc : kSweepScenarios) {
    dot(cv, {lx + 10, 100}, 7.5, loadSettlementColor(sc));
    cv.text(sc, lx + 28, 100, st.tick_font, kInk, HAlign::Left, VAlign::Middle);
    lx += 60 + cv.measure(sc, st.tick_font).width;
  }
  cv.text(seed_mode ? "dots: runs; solid: mean, dashed: mean \u00b1 sd over the seeds"
                    : "dots: runs; squares and bars: mean \u00b1 sd over the seeds of a setting",
          lx + 20, 100, st.tick_font - 2, {80, 80, 80}, HAlign::Left, VAlign::Middle);
  out.image = cv.finish();
  return out;
}

namespace {

void writeAtomically(const Image& img, const fs::path& path) {
  fs::path tmp = path;
  tmp += ".partial";
  writePng(img, tmp);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError("cannot rename " + tmp.string() + " to " + path.string());
  }
}

std::string groupTitle(const SweepTable& t, const std::vector<std::size_t>& group) {
  const SweepRun& first = t.runs[group.front()];
  std::string s;
  for (std::size_t k = 0; k < t.keys.size(); ++k) {
    if (t.keys[k] == kSeedKey) continue;
    s += (s.empty() ? "" : ", ") + t.keys[k] + " = " + first.values[k];
  }
  const int seed = t.keyIndex(kSeedKey);
  std::string seeds;
  for (std::size_t r : group)
    seeds += (seeds.empty() ? "" : ", ") +
             (seed >= 0 ? t.runs[r].values[static_cast<std::size_t>(seed)] : t.runs[r].name);
  return (s.empty() ? std::string("one recipe") : s) + "; " + kSeedKey + " = " + seeds;
}

}  // namespace

SweepFigureInputs readSweepFigureInputs(const fs::path& dir) {
  SweepFigureInputs in;
  in.dir = dir;
  in.table = readSweepTable(dir);
  const SweepTable& table = in.table;
  const auto groups = sweepEnsembles(table);
  if (groups.empty())
    throw InputError({(dir / "sweep.csv").string() + ": no run has status ok: nothing to draw"});
  Problems problems;
  for (std::size_t g = 0; g < groups.size() && g < 4; ++g) {
    EnsemblePanel panel;
    panel.title = groupTitle(table, groups[g]);
    for (std::size_t s = 0; s < kSweepScenarios.size(); ++s) {
      std::vector<RampCurve> curves;
      std::vector<double> at_f_max;
      for (std::size_t r : groups[g]) {
        const SweepRun& run = table.runs[r];
        const fs::path sc_dir = dir / run.folder / kSweepScenarios[s];
        const double v = run.outputs[s][static_cast<std::size_t>(SweepOutput::SettlementFMax)];
        // A scenario that did not run has neither a folder nor a value.
        if (!fs::exists(sc_dir) && !std::isfinite(v)) continue;
        curves.push_back(readRampCurve(sc_dir / "timeseries.csv", problems));
        at_f_max.push_back(v);
      }
      if (!curves.empty())
        panel.bands.push_back(ensembleBand(kSweepScenarios[s], curves, at_f_max));
    }
    if (!panel.bands.empty()) in.panels.push_back(std::move(panel));
  }
  problems.throwIfAny();
  if (in.panels.empty())
    throw InputError({(dir / "sweep.csv").string() + ": no ok run has a scenario folder"});
  in.subtitle = dir.string() + ": " + std::to_string(groups.size()) +
                (groups.size() == 1 ? " ensemble" : " ensembles");
  if (groups.size() > 4) in.subtitle += " (the first 4 drawn)";
  std::size_t not_ok = 0;
  for (const auto& r : table.runs) not_ok += r.status == "ok" ? 0 : 1;
  if (not_ok > 0)
    in.subtitle += "; " + std::to_string(not_ok) + (not_ok == 1 ? " run" : " runs") +
                   " failed or missing, left out";
  return in;
}

void drawSweepFigures(const fs::path& dir) {
  const SweepFigureInputs in = readSweepFigureInputs(dir);  // throws before anything is written
  const Image ensemble = renderEnsembleLoadSettlement(in.panels, in.subtitle).image;
  const Image sweep = renderSweepOutputs(in.table).image;
  writeAtomically(ensemble, dir / "ensemble_load_settlement.png");
  writeAtomically(sweep, dir / "sweep.png");
}

}  // namespace subgrade::render
