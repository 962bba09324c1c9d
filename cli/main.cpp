// pbrcheck: validation and benchmarks of a PBR shader against a double-precision reference.
// Exit codes, the same for every subcommand: 0 every check passes, 1 a check fails,
// 2 a usage or input error (a bad file, a bad option, no EGL or OpenGL 4.5).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "cli/history_command.h"
#include "gpu/gl_faults.h"
#include "gpu/watchdog.h"
#include "io/error.h"
#include "util/provenance.h"

int main(int argc, char** argv) {
  using namespace pbrcheck;
  util::setInvocation(argc, argv);
  CLI::App app{
      "pbrcheck: cross-checks a PBR shader on the GPU against a double-precision "
      "reference, and proves the check catches seeded shader bugs."};
  app.require_subcommand(1);
  app.set_version_flag("--version", util::versionString());

  cli::ValidateOptions validate;
  cli::addValidateCommand(app, validate);
  cli::BakeOptions bake;
  cli::addBakeCommand(app, bake);
  cli::RenderOptions render;
  cli::addRenderCommand(app, render);
  cli::BenchOptions bench;
  cli::addBenchCommand(app, bench);
  cli::HistoryOptions history;
  cli::addHistoryCommand(app, history);
  cli::ReportOptions report;
  cli::addReportCommand(app, report);
  cli::MergeOptions merge;
  cli::addMergeCommand(app, merge);
  cli::DevicesOptions devices;
  cli::addDevicesCommand(app, devices);
  cli::ViewOptions view;
  cli::addViewCommand(app, view);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "pbrcheck: %s\n", e.what());
    std::fprintf(stderr, "Run with --help for usage.\n");
    return kExitInputError;
  }

  // PBRCHECK_DRY_RUN=1: the command line is parsed and checked, nothing runs (tests/docs_test
  // runs every command the documentation shows; the long ones so).
  if (const char* dry = std::getenv("PBRCHECK_DRY_RUN"); dry && std::string(dry) == "1") {
    std::printf("pbrcheck: dry run: the command line is valid\n");
    return kExitPass;
  }
  try {
    gpu::shaderTimeout();  // a malformed $PBRCHECK_SHADER_TIMEOUT is refused before any work
    for (CLI::App* sub : app.get_subcommands()) {
      if (sub->get_name() == "validate") return cli::runValidate(validate);
      if (sub->get_name() == "bake") return cli::runBake(bake);
      if (sub->get_name() == "render") return cli::runRender(render);
      if (sub->get_name() == "bench") return cli::runBench(bench);
      if (sub->get_name() == "history") return cli::runHistory(history);
      if (sub->get_name() == "devices") return cli::runDevices(devices);
      if (sub->get_name() == "report") return cli::runReport(report);
      if (sub->get_name() == "merge") return cli::runMerge(merge);
      if (sub->get_name() == "view") return cli::runView(view);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "pbrcheck: %s\n", e.what());
    return kExitInputError;
  } catch (const gpu::GlFault& e) {
    // The GPU misbehaved in the check that was running: that check fails.
    std::fprintf(stderr, "pbrcheck: %s\n", e.what());
    return kExitCheckFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pbrcheck: internal error: %s\n", e.what());
    return kExitInputError;
  }
  return kExitInputError;
}
