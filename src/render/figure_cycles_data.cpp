// The cyclic figures' data: cycles.csv and the load-settlement series of each scenario.
#include <algorithm>
#include <array>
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
    if (!fs::exists(dir / io::CyclesCsv::file)) continue;
    CyclesScenario sc;
    sc.scenario = name;
    auto c = io::readNumericCsv(
        dir / io::CyclesCsv::file,
        io::columnNames(std::array{io::CyclesCsv::cycle, io::CyclesCsv::t_start,
                                   io::CyclesCsv::t_end, io::CyclesCsv::settlement_permanent,
                                   io::CyclesCsv::settlement_resilient,
                                   io::CyclesCsv::resilient_modulus}),
        pr, {.allow_non_finite = true, .allow_empty = true});
    const std::string t(io::TimeSeriesCsv::t), F(io::TimeSeriesCsv::F),
        s(io::TimeSeriesCsv::plate_settlement);
    auto ts = io::readNumericCsv(dir / io::TimeSeriesCsv::file, {t, F, s}, pr,
                                 {.allow_non_finite = true, .allow_empty = true});
    if (!pr.empty()) continue;
    sc.cycle = c[std::string(io::CyclesCsv::cycle)];
    sc.t_start = c[std::string(io::CyclesCsv::t_start)];
    sc.t_end = c[std::string(io::CyclesCsv::t_end)];
    sc.permanent = c[std::string(io::CyclesCsv::settlement_permanent)];
    sc.resilient = c[std::string(io::CyclesCsv::settlement_resilient)];
    sc.modulus = c[std::string(io::CyclesCsv::resilient_modulus)];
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
