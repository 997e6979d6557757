// plate-load sweep, sweep-task and collect: a table of runs executed by GNU parallel or a Slurm
// array, each row through the same per-row task, and the merged results.
#include "apps/sweep_command.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/exit_codes.hpp"
#include "apps/guarded_main.hpp"
#include "apps/sweep_process.hpp"
#include "core/data_files.hpp"
#include "core/error.hpp"
#include "io/output_file.hpp"
#include "render/figure_sweep.hpp"
#include "scenarios/sweep/sweep_jobs.hpp"
#include "scenarios/sweep/sweep_results.hpp"
#include "scenarios/sweep/sweep_table.hpp"

namespace fs = std::filesystem;
namespace sw = subgrade::scenarios::sweep;

namespace subgrade::apps {

namespace {

constexpr const char* kProgram = "plate-load";
/// The copy of the table in a sweep folder: what sweep-task and collect read.
constexpr const char* kTableCopy = "sweep.table";

/// A data file (a preset, the plate mesh) found as plate-load's main finds it (findDataFile), or
/// the path as given when it is nowhere: the row's own checks then name it.
fs::path resolveAsset(const fs::path& p) {
  try {
    return findDataFile(p, "data file");
  } catch (const InputError&) {
    return p;
  }
}

fs::path presetFile(const std::string& name) {
  if (name.empty() || name.find_first_of("/\\") != std::string::npos) return {};
  const fs::path p = resolveAsset(fs::path("assets/presets") / (name + ".toml"));
  return fs::exists(p) ? p : fs::path();
}

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError({"cannot read " + file.string() + ": no such file"});
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const fs::path& file, const std::string& text) {
  io::OutputFile f(file);
  f.printf("%s", text.c_str());
  f.commit();
}

/// The row's configuration as plate-load resolves it (its plate mesh), for rowFinished.
scenarios::PlateLoadConfig resolvedConfig(const sw::SweepRow& row) {
  scenarios::PlateLoadConfig c = row.cfg;
  c.plate_mesh = resolveAsset(c.plate_mesh).string();
  return c;
}

/// The folder's table, for sweep-task and collect.
sw::SweepTable folderTable(const fs::path& dir) {
  if (!fs::exists(dir / kTableCopy))
    throw InputError({dir.string() + " is not a sweep folder: no " + kTableCopy +
                      " (plate-load sweep TABLE --out " + dir.string() + " makes one)"});
  return sw::readSweepTable(dir / kTableCopy, presetFile);
}

std::string rowLabel(const sw::SweepRow& r) {
  return "row " + std::to_string(r.row) + " (" + r.name + ")";
}

// ---------------------------------------------------------------------------------------------
// sweep-task DIR ROW: the specimen (once per fingerprint, under its lock), then the row's run.

/// Deposits the row's specimen unless DIR/specimens/<fp16>/settled.ckpt exists; returns 0 or the
/// failed deposition's exit status.
int ensureSpecimen(const fs::path& dir, const sw::SweepRow& row, int threads) {
  const fs::path spec = sw::specimenFolder(dir, row);
  io::makeDirectories(spec.parent_path());
  const FileLock lock(spec.parent_path() / (row.specimen_fp + ".lock"));
  if (fs::exists(spec / "settled.ckpt")) return 0;
  io::makeDirectories(spec);
  std::vector<std::string> cmd{selfExecutable().string()};
  for (const auto& a : sw::plateLoadArguments(row)) cmd.push_back(a);
  // Settling only: no scenario runs after t_ref.
  for (const char* a : {"--scenario", "none"}) cmd.emplace_back(a);
  for (const auto& a : {std::string("--out"), spec.string(), std::string("--threads"),
                        std::to_string(threads), std::string("--no-render")})
    cmd.push_back(a);
  if (fs::exists(spec / "config.toml")) cmd.emplace_back("--resume");
  appendLine(spec / sw::kRowLog, "# plate-load sweep-task: depositing specimen " + row.specimen_fp +
                                     " for " + rowLabel(row) + ": " + shellLine(cmd));
  std::printf("sweep-task: %s: depositing specimen %s\n", rowLabel(row).c_str(),
              row.specimen_fp.c_str());
  std::fflush(stdout);
  const int st = runAndWait(cmd, spec / sw::kRowLog);
  if (st == 0 && fs::exists(spec / "settled.ckpt")) return 0;
  return st != 0 ? st : kExitFailed;
}

int sweepTask(const fs::path& dir_in, int row_no, int threads) {
  const fs::path dir = fs::absolute(dir_in);
  const sw::SweepTable t = folderTable(dir);
  const sw::SweepRow* row = t.findRow(row_no);
  if (!row)
    throw InputError({"sweep-task: row " + std::to_string(row_no) + " is not in " +
                      (dir / kTableCopy).string() + ": allowed 1.." +
                      std::to_string(t.rows.size())});
  if (threads < 1 || threads > 256)
    throw InputError(
        {"sweep-task: --threads = " + std::to_string(threads) + " is invalid: allowed 1..256"});
  const scenarios::PlateLoadConfig cfg = resolvedConfig(*row);
  const fs::path folder = sw::rowFolder(dir, *row);
  // A finished row is not touched at all: not even its lock is taken inside its folder.
  if (sw::rowFinished(folder, cfg)) {
    std::printf("sweep-task: %s is finished; skipped\n", rowLabel(*row).c_str());
    return kExitSuccess;
  }
  io::makeDirectories(dir / "locks");
  // Two tasks of one row (an engine's retry beside an orphan of a killed sweep) never overlap.
  const FileLock row_lock(dir / "locks" / (row->name + ".lock"));
  if (sw::rowFinished(folder, cfg)) {
    std::printf("sweep-task: %s is finished; skipped\n", rowLabel(*row).c_str());
    return kExitSuccess;
  }
  io::makeDirectories(folder);
  std::error_code ec;
  fs::remove(folder / sw::kTaskStatusFile, ec);
  const int spec_status = ensureSpecimen(dir, *row, threads);
  if (spec_status != 0) {
    const fs::path spec_log = sw::specimenFolder(dir, *row) / sw::kRowLog;
    appendLine(folder / sw::kRowLog, "sweep-task: the deposition of specimen " + row->specimen_fp +
                                         " failed with exit status " + std::to_string(spec_status) +
                                         " (" + spec_log.string() + ")");
    sw::writeTaskStatus(folder, {spec_status, std::numeric_limits<double>::quiet_NaN()});
    std::printf("sweep-task: %s failed: specimen deposition exit status %d\n",
                rowLabel(*row).c_str(), spec_status);
    return spec_status;
  }
  std::vector<std::string> cmd{selfExecutable().string()};
  for (const auto& a : sw::plateLoadArguments(*row)) cmd.push_back(a);
  for (const auto& a :
       {std::string("--specimen"), (sw::specimenFolder(dir, *row) / "settled.ckpt").string(),
        std::string("--out"), folder.string(), std::string("--threads"), std::to_string(threads),
        std::string("--no-render")})
    cmd.push_back(a);
  bool has_checkpoint = false;
  for (const char* s : sw::kScenarioNames)
    for (const char* f : {"checkpoint.ckpt", "checkpoint.ckpt.prev"})
      has_checkpoint = has_checkpoint || fs::exists(folder / s / f);
  if (has_checkpoint) cmd.emplace_back("--resume");
  appendLine(folder / sw::kRowLog,
             "# plate-load sweep-task: " + rowLabel(*row) + ": " + shellLine(cmd));
  const auto t0 = std::chrono::steady_clock::now();
  int st = runAndWait(cmd, folder / sw::kRowLog);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (st == 0 && !sw::rowFinished(folder, cfg)) {
    appendLine(folder / sw::kRowLog,
               "sweep-task: plate-load ended with status 0 but the row's summary.json files are "
               "incomplete");
    st = kExitFailed;
  }
  sw::writeTaskStatus(folder, {st, wall});
  if (st == 0)
    std::printf("sweep-task: %s finished in %.1f s\n", rowLabel(*row).c_str(), wall);
  else
    std::printf("sweep-task: %s failed with exit status %d: %s\n", rowLabel(*row).c_str(), st,
                sw::lastLogLine(folder).c_str());
  return st;
}

// ---------------------------------------------------------------------------------------------
// collect DIR

struct Collected {
  std::vector<sw::RowResult> results;
  int ok = 0, failed = 0, missing = 0;
};

Collected collect(const fs::path& dir, const sw::SweepTable& t) {
  Collected c;
  for (const auto& row : t.rows) {
    c.results.push_back(sw::readRowResult(sw::rowFolder(dir, row), resolvedConfig(row)));
    switch (c.results.back().status) {
      case sw::RowStatus::Ok:
        ++c.ok;
        break;
      case sw::RowStatus::Failed:
        ++c.failed;
        break;
      case sw::RowStatus::Missing:
        ++c.missing;
        break;
    }
  }
  writeText(dir / "sweep.csv", sw::sweepCsv(t, c.results));
  writeText(dir / "ensemble.csv", sw::ensembleCsv(t, c.results));
  std::printf("collect: wrote %s (%zu rows: %d ok, %d failed, %d missing) and %s\n",
              (dir / "sweep.csv").c_str(), t.rows.size(), c.ok, c.failed, c.missing,
              (dir / "ensemble.csv").c_str());
  // The figures need at least one finished row; without one the tables are still written.
  if (c.ok > 0) {
    render::drawSweepFigures(dir);
    std::printf("collect: drew %s and %s\n", (dir / "sweep.png").c_str(),
                (dir / "ensemble_load_settlement.png").c_str());
  }
  return c;
}

int collectCommand(const fs::path& dir_in) {
  const fs::path dir = fs::absolute(dir_in);
  collect(dir, folderTable(dir));
  return kExitSuccess;
}

// ---------------------------------------------------------------------------------------------
// sweep TABLE

struct SweepOptions {
  fs::path table, out;
  int jobs = 0, threads_per_job = 1;
  bool slurm = false, dry_run = false;
};

/// The per-row task's command for an engine, run from the sweep's working directory (a relative
/// config column or preset resolves there on every host).
std::string taskLine(const fs::path& cwd, const fs::path& dir, int row, int threads) {
  return "cd " + shellQuote(cwd.string()) + " && " +
         shellLine({selfExecutable().string(), "sweep-task", dir.string(), std::to_string(row),
                    "--threads", std::to_string(threads)});
}

std::string sbatchScript(const SweepOptions& o, const fs::path& cwd, const fs::path& dir,
                         const sw::SweepTable& t, const std::vector<size_t>& order) {
  std::string rows = "rows=(-";
  for (const size_t i : order) rows += " " + std::to_string(t.rows[i].row);
  rows += ")";
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# plate-load sweep of " << o.table.string() << ": " << t.rows.size()
    << " rows, one array task per row; submit with: sbatch " << (dir / "sweep.sbatch").string()
    << "\n"
    << "#SBATCH --job-name=sweep-" << o.table.stem().string() << "\n"
    << "#SBATCH --array=1-" << t.rows.size() << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << o.threads_per_job << "\n"
    << "#SBATCH --output=" << (dir / "runs" / "logs" / "%a.log").string() << "\n"
    << "# array task i runs the table's row rows[i]: the first row of each specimen first\n"
    << rows << "\n"
    << "cd " << shellQuote(cwd.string()) << " || exit 2\n"
    << "exec " << shellQuote(selfExecutable().string()) << " sweep-task "
    << shellQuote(dir.string()) << " \"${rows[$SLURM_ARRAY_TASK_ID]}\" --threads "
    << o.threads_per_job << "\n";
  return s.str();
}

int sweepCommandMain(const SweepOptions& o) {
  Problems pr;
  if (o.jobs < 0) pr.add("sweep: --jobs = " + std::to_string(o.jobs) + " is invalid: allowed >= 1");
  if (o.threads_per_job < 1 || o.threads_per_job > 256)
    pr.add("sweep: --threads-per-job = " + std::to_string(o.threads_per_job) +
           " is invalid: allowed 1..256");
  pr.throwIfAny();
  const sw::SweepTable t = sw::readSweepTable(o.table, presetFile);
  const std::string text = readText(o.table);
  const fs::path cwd = fs::current_path();
  const fs::path dir = fs::absolute(o.out.empty() ? fs::path("out/sweep") / o.table.stem() : o.out);
  if (fs::exists(dir / kTableCopy) && readText(dir / kTableCopy) != text)
    throw InputError({"sweep: " + dir.string() + " holds another sweep (its " + kTableCopy +
                      " differs from " + o.table.string() +
                      "): allowed the same table, or --out NEW_DIR"});
  const fs::path parallel = findInPath("parallel");
  if (!o.slurm && !o.dry_run && parallel.empty())
    throw InputError(
        {"sweep: GNU parallel is not installed (no 'parallel' in PATH): install "
         "it (apt-get install parallel), or write a Slurm script with --slurm"});
  const int jobs =
      o.jobs > 0
          ? o.jobs
          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / o.threads_per_job);
  const auto order = sw::jobOrder(t);
  std::string job_list;
  for (const size_t i : order)
    job_list += taskLine(cwd, dir, t.rows[i].row, o.threads_per_job) + "\n";
  const size_t specimens = sw::specimenGroups(t).size();
  if (o.dry_run) {
    std::printf("sweep: %s is valid: %zu rows, %zu specimens; the job list (%s):\n",
                o.table.c_str(), t.rows.size(), specimens, (dir / "jobs.txt").c_str());
    std::fputs(job_list.c_str(), stdout);
    return kExitSuccess;
  }
  io::makeDirectories(dir / "runs");
  if (!fs::exists(dir / kTableCopy)) writeText(dir / kTableCopy, text);
  writeText(dir / "jobs.txt", job_list);
  if (o.slurm) {
    io::makeDirectories(dir / "runs" / "logs");
    writeText(dir / "sweep.sbatch", sbatchScript(o, cwd, dir, t, order));
    std::printf(
        "sweep: %zu rows, %zu specimens: wrote %s (an array of %zu tasks, %d CPUs each)\n"
        "sweep: submit with:  sbatch %s\n"
        "sweep: when it is done: %s collect %s\n",
        t.rows.size(), specimens, (dir / "sweep.sbatch").c_str(), t.rows.size(), o.threads_per_job,
        shellQuote((dir / "sweep.sbatch").string()).c_str(),
        shellQuote(selfExecutable().string()).c_str(), shellQuote(dir.string()).c_str());
    return kExitSuccess;
  }
  const std::vector<std::string> cmd{
      parallel.string(),    "--will-cite", "--jobs",
      std::to_string(jobs), "--joblog",    (dir / "joblog.txt").string(),
      "--resume-failed",    "-a",          (dir / "jobs.txt").string()};
  std::printf("sweep: %zu rows, %zu specimens, %d jobs x %d threads: %s\n", t.rows.size(),
              specimens, jobs, o.threads_per_job, shellLine(cmd).c_str());
  std::fflush(stdout);
  const int st = runAndWait(cmd);
  const Collected c = collect(dir, t);
  for (size_t k = 0; k < t.rows.size(); ++k) {
    const sw::RowResult& r = c.results[k];
    if (r.status == sw::RowStatus::Ok) continue;
    const fs::path folder = sw::rowFolder(dir, t.rows[k]);
    const std::string last = sw::lastLogLine(folder);
    if (r.status == sw::RowStatus::Failed)
      std::fprintf(stderr, "%s: sweep: %s failed with exit status %d: %s\n", kProgram,
                   rowLabel(t.rows[k]).c_str(), *r.exit_code, last.c_str());
    else
      std::fprintf(stderr, "%s: sweep: %s did not finish%s%s\n", kProgram,
                   rowLabel(t.rows[k]).c_str(), last.empty() ? "" : ": ", last.c_str());
  }
  if (c.ok == static_cast<int>(t.rows.size())) {
    std::printf("sweep: all %zu rows finished\n", t.rows.size());
    return kExitSuccess;
  }
  std::fprintf(stderr, "%s: sweep: %d of %zu rows did not finish (GNU parallel status %d)\n",
               kProgram, c.failed + c.missing, t.rows.size(), st);
  return kExitFailed;
}

}  // namespace

std::optional<int> sweepCommand(int argc, char** argv) {
  if (argc < 2) return std::nullopt;
  const std::string sub = argv[1];
  if (sub != "sweep" && sub != "sweep-task" && sub != "collect") return std::nullopt;
  CLI::App app{"plate-load " + sub};
  SweepOptions o;
  std::string dir;
  int row = 0, threads = 1;
  if (sub == "sweep") {
    app.description(
        "Runs a table of plate-load runs (one per row; columns: configuration keys, optional "
        "description and preset or config) through GNU parallel, or writes a Slurm array "
        "script (--slurm). Resumable: run the same command again. docs/parameter-studies.md");
    app.add_option("TABLE", o.table, "the sweep table (CSV or whitespace-separated)")->required();
    app.add_option("--out", o.out, "the sweep folder (default out/sweep/<table name>)");
    app.add_option("--jobs", o.jobs, "rows run at once (default: cores / threads per job)");
    app.add_option("--threads-per-job", o.threads_per_job, "threads of each row's run")
        ->capture_default_str();
    app.add_flag("--slurm", o.slurm, "write DIR/sweep.sbatch (a Slurm job array); do not submit");
    app.add_flag("--dry-run", o.dry_run, "validate the table and print the job list only");
  } else if (sub == "sweep-task") {
    app.description(
        "Runs one row of a sweep folder: its shared specimen (deposited once, under a "
        "lock), then its run; the command GNU parallel and Slurm execute");
    app.add_option("DIR", dir, "the sweep folder")->required();
    app.add_option("ROW", row, "the row's 1-based number in the table")->required();
    app.add_option("--threads", threads, "threads of the run")->capture_default_str();
  } else {
    app.description("Merges the results of a sweep folder into DIR/sweep.csv and DIR/ensemble.csv");
    app.add_option("DIR", dir, "the sweep folder")->required();
  }
  app.footer(exitStatusHelp(false));
  // CLI11 sees the subcommand's arguments with the subcommand as the program name.
  const std::string program = std::string(kProgram) + " " + sub;
  if (const auto status =
          parseCommandLine(app, argc - 1, argv + 1, program.c_str(), " (see --help)"))
    return *status;
  return guardedMain(kProgram, [&] {
    if (sub == "sweep") return sweepCommandMain(o);
    if (sub == "sweep-task") return sweepTask(dir, row, threads);
    return collectCommand(dir);
  });
}

}  // namespace subgrade::apps
