// rootdem: simulate, render and measure plant roots growing through soil (2D DEM).
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <malloc.h>
#include <new>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include "app/commands.hpp"
#include "app/render_threads.hpp"
#include "common/error.hpp"
#include "common/program_paths.hpp"

namespace {

// The exit status is a contract (README.md, "Exit status"); this is the one place that sets it.
enum ExitStatus : int {
  kSuccess = 0,
  kFailed = 1,        // a run or a check ran and failed
  kBadInput = 2,      // what, where, allowed
  kEnvironment = 3,   // disk, permissions, spawn, a missing program, a directory in use
  kInternal = 4,      // a bug: the message ends with "please report"
  kInconclusive = 5,  // nothing could be evaluated
};

int say(const char* kind, const std::string& what, int status) {
  std::cerr << "rootdem: " << kind << ": " << what << "\n";
  return status;
}

// Maps the exception being handled to its exit status, printing its one-line message.
int exit_status_of_current_exception() {
  try {
    throw;
  } catch (const rootdem::RunFailed& e) {
    return say("failed", e.what(), kFailed);
  } catch (const rootdem::InputError& e) {
    return say("error", e.what(), kBadInput);
  } catch (const rootdem::EnvironmentError& e) {
    return say("system error", e.what(), kEnvironment);
  } catch (const std::filesystem::filesystem_error& e) {
    return say("system error", e.what(), kEnvironment);
  } catch (const std::bad_alloc&) {
    return say("system error", "out of memory", kEnvironment);
  } catch (const rootdem::Inconclusive& e) {
    return say("inconclusive", e.what(), kInconclusive);
  } catch (const std::exception& e) {
    return say("internal error", std::string(e.what()) + " -- this is a bug in rootdem, please report", kInternal);
  } catch (...) {
    return say("internal error", "unknown exception -- this is a bug in rootdem, please report", kInternal);
  }
}

// A run started by `rootdem sweep` (or `report`) dies with the process that started it, so a
// killed sweep leaves no orphan writing into its run directories.
void die_with_parent() {
  const char* parent = std::getenv("ROOTDEM_PARENT_PID");
  if (!parent || !*parent) return;
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (std::to_string(::getppid()) != parent) ::_exit(kEnvironment);  // the parent is already gone
}

// Large arrays from the heap, not each from its own mmap: glibc maps every allocation above its
// threshold (128 KiB until the first such block is freed) at the same offset in a page, so the
// simulator's per-element arrays (226 KiB each on the paper bed) all began 16 bytes into a page,
// and a loop that streams ten of them at once conflicted with itself in the L1 cache: the
// integration after an in-process consolidation ran at a quarter of the speed it has on a bed
// loaded from the cache (experiments/bench/2026-12-17_array_placement.md). A process setting, so
// it is made here, by the program, never by the libraries.
void place_large_arrays_on_the_heap() { ::mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024); }

}  // namespace

int main(int argc, char** argv) {
  place_large_arrays_on_the_heap();
  die_with_parent();
  CLI::App app{"rootdem: 2D DEM of a root elongating through soil, rendered and measured"};
  app.require_subcommand(1);
  app.set_version_flag("--version", rootdem::rootdem_version() + " (" + rootdem::rootdem_git_commit() + ")");
  rootdem::cli::add_check_command(app);
  rootdem::cli::add_simulate_command(app);
  rootdem::cli::add_bench_command(app);
  rootdem::cli::add_sweep_command(app);
  rootdem::cli::add_render_command(app);
  rootdem::cli::add_export_command(app);
  rootdem::cli::add_bench_render_command(app);
  rootdem::cli::add_analyze_command(app);
  rootdem::cli::add_bench_analysis_command(app);
  rootdem::cli::add_report_command(app);
  rootdem::cli::add_compare_command(app);
  rootdem::cli::add_study_command(app);
  // Runs when the command line is parsed, before the command: process-wide settings are decided
  // here, once, while the process has one thread and no GL context.
  app.parse_complete_callback([] { rootdem::cli::decide_render_threads(); });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);  // prints the usage error (or --help, --version)
    return status == 0 ? kSuccess : kBadInput;
  } catch (...) {
    return exit_status_of_current_exception();
  }
  return kSuccess;
}
