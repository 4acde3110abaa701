/// @file
/// dcmstress: the CLI. Thin: parses, calls the libraries, reports.
/// Exit status: 0 success, 1 internal failure, 2 bad input (CLI, file, config)
/// or a file the user can fix (permission, full disk, a path that is a file),
/// 3 regression found by `check`, 130 interrupted (Ctrl-C) with the work done so far kept.

#include <algorithm>
#include <csignal>
#include <exception>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "dcmstress/exit_status.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/text_file.hpp"

int main(int argc, char** argv) {
  // Past a file size limit (RLIMIT_FSIZE) write(2) then fails with EFBIG,
  // reported like a full disk, instead of the default SIGXFSZ killing us.
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"dcmstress: a headless stress-test suite for humanoid push and stumble recovery.\n"
               "Run 'dcmstress COMMAND --help' for the options and details of a command."};
  app.set_version_flag("--version", std::string("dcmstress ") + DCMSTRESS_VERSION);
  app.require_subcommand(1);
  dcmstress::app::add_plan_command(app);
  dcmstress::app::add_step_adjust_command(app);
  dcmstress::app::add_robot_command(app);
  dcmstress::app::add_episode_command(app);
  dcmstress::app::add_run_command(app);
  dcmstress::app::add_merge_command(app);
  dcmstress::app::add_check_command(app);
  dcmstress::app::add_max_push_command(app);

  const std::vector<CLI::App*> commands = app.get_subcommands({});
  const auto is_command = [&](const char* word) {
    return std::any_of(commands.begin(), commands.end(), [&](const CLI::App* c) { return c->check_name(word); });
  };
  if (argc > 1 && argv[1][0] != '-' && !is_command(argv[1])) {
    std::string names;
    for (const CLI::App* command : commands) names += (names.empty() ? "" : ", ") + command->get_name();
    std::cerr << "dcmstress: '" << argv[1] << "' is not a command (commands: " << names
              << "; run dcmstress --help for what each does)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "dcmstress: " << e.what() << "\n(run with --help for the allowed options)\n";
    return 2;
  } catch (const dcmstress::InputError& e) {
    std::cerr << "dcmstress: " << e.what() << "\n";
    return 2;
  } catch (const std::system_error& e) {
    // A file the system could not write (or read): the user's to fix when it
    // is a permission, a full disk, a file size limit or a path.
    if (dcmstress::io::user_can_fix(e.code())) {
      std::cerr << "dcmstress: " << e.what() << "\n";
      return 2;
    }
    std::cerr << "dcmstress: internal error: " << e.what() << "\n";
    return 1;
  } catch (const dcmstress::ExitStatus& e) {
    std::cerr << "dcmstress: " << e.what() << "\n";
    return e.status();
  } catch (const std::exception& e) {
    std::cerr << "dcmstress: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
