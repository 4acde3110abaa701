/// @file
/// `dcmstress run CAMPAIGN --out DIR`: its flags mapped onto
/// campaign::run_campaign_command (campaign/run_command.hpp).

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "commands.hpp"
#include "dcmstress/campaign/run_command.hpp"
#include "dcmstress/executor/shard.hpp"
#include "dcmstress/input_error.hpp"

namespace dcmstress::app {
namespace {

struct RunCommandOptions {
  std::string file, out;
  std::optional<unsigned> threads;
  std::optional<std::string> shard, shard_from_env, engine, controller;
  bool resume = false, force = false, quiet = false, mpi = false, no_shared_prefix = false;
  std::optional<std::size_t> inject_failure;
  std::string command_line;  ///< for the manifest
};

executor::Shard shard_of(const RunCommandOptions& o) {
  if (o.shard && o.shard_from_env) throw InputError("--shard, --shard-from-env: give one of them");
  if (o.shard) return executor::parse_shard(*o.shard, "--shard");
  if (!o.shard_from_env) return {};
  const std::string& vars = *o.shard_from_env;
  const std::size_t slash = vars.find('/');
  if (slash == std::string::npos) throw InputError("--shard-from-env: '" + vars + "' is not VAR_K/VAR_N");
  const auto value = [&](const std::string& name) {
    const char* v = std::getenv(name.c_str());
    if (!v) throw InputError("--shard-from-env: the environment variable " + name + " is not set");
    return std::string(v);
  };
  const std::string k = value(vars.substr(0, slash));
  return executor::parse_shard(k + "/" + value(vars.substr(slash + 1)), "--shard-from-env " + vars);
}

void run(const RunCommandOptions& o) {
  if (o.threads && *o.threads < 1) throw InputError("-j: must be at least 1");
  campaign::RunRequest request;
  request.existing = existing_results(o.resume, o.force);
  request.campaign_file = o.file;
  request.out = o.out;
  request.shard = shard_of(o);
  request.engine = o.engine;
  request.controller = o.controller;
  request.mpi = executor::detect_mpi_launch(o.mpi);
  request.threads = o.threads.value_or(request.mpi.active() ? 1u : std::max(1u, std::thread::hardware_concurrency()));
  request.quiet = o.quiet;
  request.inject_failure = o.inject_failure;
  request.shared_prefix = !o.no_shared_prefix;
  request.command_line = o.command_line;
  campaign::run_campaign_command(request, std::cout);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = add_command(
      app, "run", "Run a Monte Carlo campaign of episodes into an output folder (threads, shards, MPI)",
      "Every case of perturbations (schema: campaigns/campaign-example.toml) runs under\n"
      "every strategy, on -j threads. Episodes are journalled in --out as they finish; at the end --out holds\n"
      "episodes.csv, recovery.csv, summary.json, report.md, manifest.json and SVG plots, and the recovery table\n"
      "is printed. Ctrl-C lets the running episodes finish and exits with status 130; --resume continues.\n"
      "Under MPI (OpenMPI's 'mpirun -n N dcmstress run ...', detected by OMPI_COMM_WORLD_SIZE > 1, or --mpi)\n"
      "rank 0 writes --out and hands out episodes one at a time to whichever rank is free; every rank, rank 0\n"
      "included, runs -j threads (default 1 under MPI). On Ctrl-C or SIGTERM mpirun signals the ranks a second\n"
      "later and kills them a second after that; 'kill -USR2 <mpirun pid>' reaches every rank at once and lets the\n"
      "running episodes finish (exit status 130). Finished episodes are in the journal either way.");
  cmd->add_option("campaign", o->file, "campaign file (TOML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "output folder")->required();
  cmd->add_option("-j,--jobs", o->threads, "threads (default: all cores; under MPI: 1 per rank)");
  cmd->add_option("--engine", o->engine, engine_help());
  cmd->add_option("--controller", o->controller,
                  "whole-body controller, replacing the file's `controller`: inverse-dynamics | qp (default: the "
                  "robot.toml's [controller] kind)");
  cmd->add_option("--shard", o->shard, "run only shard K of N (K in 0..N-1): the episodes whose index is K mod N");
  cmd->add_option(
      "--shard-from-env", o->shard_from_env,
      "the shard from two environment variables VAR_K/VAR_N, e.g. SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT");
  cmd->add_flag("--resume", o->resume, "continue the results of this campaign in --out (after a kill or Ctrl-C)");
  cmd->add_flag("--force", o->force, "replace the campaign results in --out");
  cmd->add_flag("-q,--quiet", o->quiet, "no progress on stderr");
  cmd->add_flag("--no-shared-prefix", o->no_shared_prefix,
                "simulate every episode from the start; by default episodes that differ only in their\n"
                "perturbations simulate the walk before the first one once (the results are the same)");
  cmd->add_flag("--mpi", o->mpi,
                "run as a rank of an MPI job also when OMPI_COMM_WORLD_SIZE does not say so (e.g. under srun)");
  cmd->add_option("--inject-failure", o->inject_failure, "test hook: episode INDEX throws instead of running")
      ->group("");
  cmd->callback([o] {
    o->command_line =
        "dcmstress run " + o->file + " --out " + o->out + (o->threads ? " -j " + std::to_string(*o->threads) : "") +
        (o->engine ? " --engine " + *o->engine : "") + (o->controller ? " --controller " + *o->controller : "") +
        (o->mpi ? " --mpi" : "") + (o->shard ? " --shard " + *o->shard : "") +
        (o->shard_from_env ? " --shard-from-env " + *o->shard_from_env : "") + (o->resume ? " --resume" : "") +
        (o->force ? " --force" : "") + (o->no_shared_prefix ? " --no-shared-prefix" : "");
    run(*o);
  });
}

}  // namespace dcmstress::app
