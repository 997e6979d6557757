// The cyclic figures' data: cycles.csv and the load-settlement series of each scenario.
#include <algorithm>
#include <string>

#include "core/error.hpp"
#include "io/csv_reader.hpp"
#include "io/result_schema.hpp"
#include "render/figures.hpp"

namespace subgrade::render {

namespace fs = std::filesystem;

std::vector<CyclesScenario> readCycleResults(const fs::path& results_dir) {
  std::vector<CyclesScenario> out;
  Problems pr;
  for (const char* name : {"fixed", "viscoelastic"}) {
    const fs::path dir = results_dir / name;
    if (!fs::exists(dir / "cycles.csv")) continue;
    CyclesScenario sc;
    sc.scenario = name;
    auto c = io::readNumericCsv(dir / "cycles.csv",
                                {"cycle", "t_start_s", "t_end_s", "settlement_permanent_m",
                                 "settlement_resilient_m", "resilient_modulus_Pa"},
                                pr, {.allow_non_finite = true, .allow_empty = true});
    const std::string t(io::TimeSeriesCsv::t), F(io::TimeSeriesCsv::F),
        s(io::TimeSeriesCsv::plate_settlement);
    auto ts = io::readNumericCsv(dir / io::TimeSeriesCsv::file, {t, F, s}, pr,
                                 {.allow_non_finite = true, .allow_empty = true});
    if (!pr.empty()) continue;
    sc.cycle = c["cycle"];
    sc.t_start = c["t_start_s"];
    sc.t_end = c["t_end_s"];
    sc.permanent = c["settlement_permanent_m"];
    sc.resilient = c["settlement_resilient_m"];
    sc.modulus = c["resilient_modulus_Pa"];
    sc.t = ts[t];
    sc.F = ts[F];
    sc.settlement = ts[s];
    out.push_back(std::move(sc));
  }
  pr.throwIfAny();
  return out;
}

std::vector<int> loopCycles(const std::vector<CyclesScenario>& all) {
  std::size_t n = 0;
  for (const auto& sc : all) n = std::max(n, sc.cycle.size());
  std::vector<int> pick;
  for (const std::size_t k : {std::size_t{1}, std::size_t{10}, std::size_t{100}, n})
    if (k >= 1 && k <= n && std::find(pick.begin(), pick.end(), int(k)) == pick.end())
      pick.push_back(static_cast<int>(k));
  return pick;
}

}  // namespace subgrade::render
