// llmbt: the command line. Exit status: 0 success, 2 bad input (one line on stderr), 1 an
// internal error (also one line).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "llmbt/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"llmbt: robot tasks from plain language with behavior trees that grow at run time",
               "llmbt"};
  app.set_version_flag("--version", std::string("llmbt ") + LLMBT_VERSION);
  app.require_subcommand(1);
  llmbt::app::add_run_command(app);
  llmbt::app::add_plan_command(app);
  llmbt::app::add_parse_commands(app);
  llmbt::app::add_parser_eval_command(app);
  llmbt::app::add_train_parser_command(app);
  llmbt::app::add_reason_command(app);
  llmbt::app::add_perception_commands(app);
  llmbt::app::add_recognition_eval_command(app);
  llmbt::app::add_bench_command(app);
  llmbt::app::add_atl_commands(app);
  llmbt::app::add_bt_commands(app);
  llmbt::app::add_map_commands(app);

  try {
    // CLI11 would answer `llmbt fly` with "A subcommand is required"; name the real problem.
    const auto known =
        app.get_subcommands([&](CLI::App* sub) { return argc > 1 && sub->check_name(argv[1]); });
    if (argc > 1 && argv[1][0] != '-' && known.empty()) {
      std::cerr << llmbt::one_line("llmbt: unknown command '" + std::string(argv[1]) +
                                   "' (see llmbt --help)")
                << "\n";
      return 2;
    }
    app.parse(argc, argv);
    return 0;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << llmbt::one_line(std::string("llmbt: ") + e.what() + " (see llmbt --help)") << "\n";
    return 2;
  } catch (const llmbt::app::TaskFailed& e) {
    return e.exit_code;
  } catch (const llmbt::InputError& e) {
    std::cerr << "llmbt: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << llmbt::one_line(std::string("llmbt: internal error: ") + e.what()) << "\n";
    return 1;
  }
}
