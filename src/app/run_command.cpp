// `pdpipe run`: case -> body -> simulation -> run folder (docs/run-folder.md).
#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <omp.h>

#include "app/case_body.hpp"
#include "app/commands.hpp"
#include "app/progress.hpp"
#include "core/build_body.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/case_toml.hpp"
#include "io/flaws_vtp.hpp"
#include "io/run_table.hpp"
#include "io/vtu_series.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/x_server.hpp"
#include "solvers/run.hpp"

namespace pdp::app {

namespace fs = std::filesystem;
using clock = std::chrono::steady_clock;

namespace {

// Set by SIGINT/SIGTERM; the step loop checks it, writes a checkpoint and stops cleanly.
std::atomic<bool> g_stop_requested{false};
extern "C" void request_stop(int) { g_stop_requested = true; }

constexpr char kCheckpointMagic[8] = {'P', 'D', 'P', 'C', 'K', 'P', 'T', '1'};
constexpr double kCheckpointEvery_s = 300;

double seconds_since(clock::time_point t) {
  return std::chrono::duration<double>(clock::now() - t).count();
}

void write_checkpoint(const fs::path& dir, const Simulation& sim) {
  write_atomic_with(dir / "checkpoint.bin", [&](const fs::path& temp) {
    std::ofstream out(temp, std::ios::binary);
    out.write(kCheckpointMagic, 8);
    const std::int64_t n = sim.body().n(), k = std::int64_t(sim.body().coef.size());
    out.write(reinterpret_cast<const char*>(&n), 8);
    out.write(reinterpret_cast<const char*>(&k), 8);
    sim.write_checkpoint(out);
    if (!out) throw std::runtime_error("could not write the checkpoint " + temp.string());
  });
}

void read_checkpoint(const fs::path& dir, Simulation& sim) {
  std::ifstream in(dir / "checkpoint.bin", std::ios::binary);
  if (!in) throw std::runtime_error((dir / "checkpoint.bin").string() + ": no checkpoint to resume from");
  char magic[8];
  std::int64_t n = 0, k = 0;
  in.read(magic, 8);
  in.read(reinterpret_cast<char*>(&n), 8);
  in.read(reinterpret_cast<char*>(&k), 8);
  if (!in || std::memcmp(magic, kCheckpointMagic, 8) != 0 || n != sim.body().n() ||
      k != std::int64_t(sim.body().coef.size()))
    throw std::runtime_error((dir / "checkpoint.bin").string() +
                             ": not a checkpoint of this case (was case.toml edited?)");
  sim.read_checkpoint(in);
}

}  // namespace

int run_command(const RunArgs& args) {
  Case kase;
  fs::path dir;
  if (args.resume) {
    if (args.case_file.empty()) throw std::runtime_error("--resume needs the run folder: pdpipe run --resume DIR");
    dir = args.case_file;
    kase = load_case(dir / "case.toml");
  } else {
    kase = args.case_file.empty() ? default_case() : load_case(args.case_file);
    dir = args.out.empty() ? fs::path("runs") / kase.name : args.out;
    if (fs::exists(dir) && !fs::is_empty(dir)) {
      if (!args.force)
        throw std::runtime_error(fmt::format(
            "{} already holds a run; use --force to replace it, --resume to continue it, or -o "
            "to choose another folder", dir.string()));
      // --force replaces a run folder, never a folder of anything else.
      if (!fs::exists(dir / "case.toml"))
        throw std::runtime_error(fmt::format(
            "{} is not empty and holds no run (no case.toml): not replacing it, even with --force",
            dir.string()));
      fs::remove_all(dir);
    }
  }
  if (args.threads > 0) omp_set_num_threads(args.threads);
  const RunResult result = execute_run(kase, dir, args);
  return result.stopped ? 130 : 0;
}

RunResult execute_run(Case kase, const fs::path& dir, const RunArgs& args) {
  const auto t_setup = clock::now();
  for (const auto& w : case_warnings(kase)) std::cerr << "pdpipe: warning: " << w << "\n";
  const int threads = omp_get_max_threads();

  auto [geo, body] = build_case_body(kase);
  if (kase.solver.kind == "explicit" && kase.solver.dt == 0.0)
    kase.solver.dt = 0.8 * ExplicitIntegrator::stable_dt(body, kase.material.density);
  const std::int64_t points = body.points(), bonds = body.bonds(), prebroken = body.prebroken;

  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(kase, std::move(body));
  } catch (const CaseError& e) {
    throw case_file_error(kase, e);
  }

  fs::create_directories(dir / "frames");
  PvdSeries series(dir);
  std::vector<StepRecord> rows;
  if (args.resume) {
    read_checkpoint(dir, *sim);
    rows = read_response_csv(dir / "response.csv", sim->step());
    series.reload(sim->step());
  } else {
    if (!kase.specimen.geo.empty())  // the resolved case must work from the run folder too
      kase.specimen.geo = fs::absolute(kase.source.parent_path() / kase.specimen.geo).string();
    write_file_atomic(dir / "case.toml", to_toml(kase));
    if (!geo.flaws.empty()) write_polylines_vtp(dir / "flaws.vtp", geo.flaws.outlines());
  }
  const double setup_s = seconds_since(t_setup);

  const OutputSpec& out = kase.output;
  double output_s = 0;
  auto write_output = [&](const StepRecord& rec) {
    const auto t0 = clock::now();
    const auto obs = sim->observe(out.has("damage"), out.has("bond_damage"),
                                  out.has("strain_energy_density"));
    const FrameInfo info{rec.step, rec.time, rec.axial_stress * 1e-6, rec.axial_strain, kase.name,
                         kase.solver.kind == "explicit" ? "s"
                         : kase.solver.kind == "adr"    ? "step"
                         : kase.loading.kind == "displacement" ? "m"
                                                        : "load factor"};
    write_frame(dir / frame_name(rec.step), sim->body(), sim->fields(), obs,
                FrameContent{out.has("displacement"), false}, info);
    series.add(rec.time, frame_name(rec.step));
    write_file_atomic(dir / "response.csv", response_csv(rows));
    output_s += seconds_since(t0);
  };

  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  if (!args.resume) write_output(StepRecord{});

  const int first = sim->step(), last = kase.solver.steps;
  Progress progress(kase.name, first, last, args.quiet);
  const auto t_loop = clock::now();
  auto last_checkpoint = clock::now();
  bool stopped = false;
  long force_evaluations = 0;
  sim->set_stop([] { return g_stop_requested.load(); });
  while (!sim->finished()) {
    const StepRecord rec = sim->advance();
    if (rec.partial) {  // stopped inside a quasi-static increment: its state is checkpointed
      write_file_atomic(dir / "response.csv", response_csv(rows));
      write_checkpoint(dir, *sim);
      stopped = true;
      break;
    }
    force_evaluations += rec.iterations;
    rows.push_back(rec);
    progress.update(rec);
    const bool frame = (out.every > 0 && rec.step % out.every == 0) || sim->finished();
    if (frame) write_output(rec);
    if (g_stop_requested || seconds_since(last_checkpoint) > kCheckpointEvery_s) {
      if (!frame) write_file_atomic(dir / "response.csv", response_csv(rows));
      write_checkpoint(dir, *sim);
      last_checkpoint = clock::now();
      if (g_stop_requested) {
        stopped = true;
        break;
      }
    }
  }
  if (!rows.empty()) progress.update(rows.back(), true);
  progress.finish();
  const double loop_s = seconds_since(t_loop);
  if (!stopped && fs::exists(dir / "checkpoint.bin")) fs::remove(dir / "checkpoint.bin");

  const Timings& tm = sim->timings();
  const double solve_s = tm.force_s + tm.update_s;
  const Peak peak = find_peak(rows);
  nlohmann::ordered_json j;
  j["case"] = kase.name;
  j["status"] = stopped ? "stopped (resume with: pdpipe run --resume " + dir.string() + ")" : "finished";
  j["points"] = points;
  j["bonds"] = bonds;
  j["prebroken_bonds"] = prebroken;
  j["steps"] = sim->step();
  j["force_evaluations"] = force_evaluations;
  j["threads"] = threads;
  j["wall_s"] = setup_s + loop_s;
  j["bond_updates_per_s"] = solve_s > 0 ? double(bonds) * force_evaluations / solve_s : 0.0;
  j["timing_s"] = {{"setup", setup_s}, {"force", tm.force_s}, {"update", tm.update_s},
                   {"output", output_s}, {"other", std::max(0.0, loop_s - solve_s - output_s)}};
  j["micromodulus_N_per_m6"] = sim->body().c;
  j["horizon_m"] = kase.horizon();
  j["stable_dt_s"] = sim->explicit_stable_dt();
  j["dt"] = kase.solver.dt;
  j["dt_unit"] = kase.solver.kind == "explicit" ? "s" : "pseudo step (ADR)";
  j["solver"] = kase.solver.kind;
  if (const QuasiStaticSolver* qs = sim->quasistatic()) {
    // With force_evaluations (rejected attempts and commits included) the solver's cost.
    j["tolerance"] = kase.solver.tolerance;
    j["increments"] = qs->stats().increments;
    j["cut_increments"] = qs->stats().cuts;
    j["worst_residual"] = qs->stats().worst_residual;
    j["load_level"] = qs->level();
    j["load_level_unit"] = kase.loading.kind == "displacement" ? "m per layer" : "traction factor";
  }
  j["peak_stress_MPa"] = peak.stress_MPa;
  j["peak_strain"] = peak.strain;
  j["peak_step"] = peak.step;
  j["broken_bonds"] = rows.empty() ? 0 : rows.back().broken;
  write_file_atomic(dir / "summary.json", j.dump(2) + "\n");

  if (!args.quiet)
    std::cerr << fmt::format(
        "pdpipe: {} in {}: {} points, {} bonds, {} steps, {:.3g} bond updates/s on {} threads\n"
        "  timing: setup {:.2f} s, force {:.2f} s, update {:.2f} s, output {:.2f} s\n",
        stopped ? "stopped" : "finished", dir.string(), points, bonds, sim->step(),
        j["bond_updates_per_s"].get<double>(), threads, setup_s, tm.force_s, tm.update_s, output_s);
  if (!stopped && args.render) {
    const auto t0 = clock::now();
    pipeline::PrivateXServer x;
    pipeline::render_run(dir, pipeline::RenderOptions{});
    if (!args.quiet)
      std::cerr << fmt::format("  images in {} ({:.1f} s)\n", (dir / "images").string(), seconds_since(t0));
  }
  return {stopped, peak.stress_MPa, peak.strain, setup_s + loop_s, points, bonds};
}

}  // namespace pdp::app
